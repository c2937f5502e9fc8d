set(classes
  vtkAnalyticFlowSource
  vtkFlowVolumeFilter)

# The algorithmic core: plain C++ (no VTK types in its interfaces), not wrapped.
set(sources
  FlowVolumeBuilder.cxx
  FlowVolumeCellChecks.cxx
  FlowVolumeCellSolver.cxx
  FlowVolumeCellTypeRules.cxx
  FlowVolumeCollectiveField.cxx
  FlowVolumeCompositeField.cxx
  FlowVolumeDataSetField.cxx
  FlowVolumeGeometryChecks.cxx
  FlowVolumeIntegrator.cxx
  FlowVolumeLocatorField.cxx
  FlowVolumeParallel.cxx
  FlowVolumeStructuredFields.cxx)
set(private_headers
  FlowVolumeAnalyticFlows.h
  FlowVolumeBuffer.h
  FlowVolumeBuilder.h
  FlowVolumeCellChecks.h
  FlowVolumeCellSolver.h
  FlowVolumeCellTypeRules.h
  FlowVolumeCollectiveField.h
  FlowVolumeCompositeField.h
  FlowVolumeDataSetField.h
  FlowVolumeDataSetFieldInternals.h
  FlowVolumeField.h
  FlowVolumeGeometry.h
  FlowVolumeGeometryChecks.h
  FlowVolumeIntegrator.h
  FlowVolumeLocatorField.h
  FlowVolumeParallel.h
  FlowVolumeStructuredFields.h)

vtk_module_add_module(FlowVolumes::Filters
  CLASSES ${classes}
  SOURCES ${sources}
  PRIVATE_HEADERS ${private_headers})
