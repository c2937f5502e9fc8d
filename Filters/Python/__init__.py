"""FlowVolumes for plain VTK Python.

    from flowvolumes.FlowVolumesFilters import vtkFlowVolumeFilter, vtkAnalyticFlowSource

The ParaView plugin (FlowVolumes.so) exposes the same filter to pvpython as
``FlowVolume``.
"""
