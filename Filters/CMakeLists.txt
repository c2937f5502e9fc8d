set(classes
  vtkAnalyticFlowSource
  vtkFlowVolumeFilter)

# Not wrapped: the algorithmic core, plain C++ (no VTK types in its interfaces),
# and the filter's VTK-side rooms (FlowVolumeDataSetField, FlowVolumeOutput,
# FlowVolumeParallel, FlowVolumePreparedField, FlowVolumeSeedPolyData).
set(sources
  FlowVolumeBuilder.cxx
  FlowVolumeCollectiveField.cxx
  FlowVolumeDataSetField.cxx
  FlowVolumeIntegrator.cxx
  FlowVolumeOutput.cxx
  FlowVolumeParallel.cxx
  FlowVolumePreparedField.cxx
  FlowVolumeSeedPolyData.cxx)
set(private_headers
  FlowVolumeAnalyticFlows.h
  FlowVolumeBuffer.h
  FlowVolumeBuilder.h
  FlowVolumeCollectiveField.h
  FlowVolumeDataSetField.h
  FlowVolumeField.h
  FlowVolumeGeometry.h
  FlowVolumeIntegrator.h
  FlowVolumeOutput.h
  FlowVolumeParallel.h
  FlowVolumePreparedField.h
  FlowVolumeSeedPolyData.h)

vtk_module_add_module(FlowVolumes::Filters
  CLASSES ${classes}
  SOURCES ${sources}
  PRIVATE_HEADERS ${private_headers})
