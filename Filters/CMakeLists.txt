set(classes
  vtkAnalyticFlowSource
  vtkFlowVolumeFilter)

# The algorithmic core: plain C++ (no VTK types in its interfaces), not wrapped.
set(sources
  FlowVolumeBuilder.cxx
  FlowVolumeCollectiveAdvection.cxx
  FlowVolumeCollectiveField.cxx
  FlowVolumeDataSetField.cxx
  FlowVolumeFront.cxx
  FlowVolumeIntegrator.cxx
  FlowVolumeLayer.cxx
  FlowVolumeParallel.cxx
  FlowVolumeParticlePool.cxx
  FlowVolumeSeed.cxx)
set(private_headers
  FlowVolumeAnalyticFlows.h
  FlowVolumeBuffer.h
  FlowVolumeBuilder.h
  FlowVolumeCollectiveAdvection.h
  FlowVolumeCollectiveField.h
  FlowVolumeDataSetField.h
  FlowVolumeField.h
  FlowVolumeFront.h
  FlowVolumeGeometry.h
  FlowVolumeIntegrator.h
  FlowVolumeLayer.h
  FlowVolumeParallel.h
  FlowVolumeParticlePool.h
  FlowVolumeSeed.h)

vtk_module_add_module(FlowVolumes::Filters
  CLASSES ${classes}
  SOURCES ${sources}
  PRIVATE_HEADERS ${private_headers})
