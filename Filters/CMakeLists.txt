set(classes
  vtkAnalyticFlowSource
  vtkFlowVolumeFilter)

# The algorithmic core: plain C++ (no VTK types in its interfaces), not wrapped.
set(sources
  FlowVolumeBuilder.cxx
  FlowVolumeCollectiveField.cxx
  FlowVolumeDataSetField.cxx
  FlowVolumeIntegrator.cxx
  FlowVolumeParallel.cxx)
set(private_headers
  FlowVolumeAnalyticFlows.h
  FlowVolumeBuffer.h
  FlowVolumeBuilder.h
  FlowVolumeCollectiveField.h
  FlowVolumeDataSetField.h
  FlowVolumeField.h
  FlowVolumeGeometry.h
  FlowVolumeIntegrator.h
  FlowVolumeParallel.h)

vtk_module_add_module(FlowVolumes::Filters
  CLASSES ${classes}
  SOURCES ${sources}
  PRIVATE_HEADERS ${private_headers})
