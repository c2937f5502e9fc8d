set(classes
  vtkAnalyticFlowSource
  vtkFlowVolumeFilter
  vtkFlowVolumeVectorNames)

# Not wrapped: the algorithmic core, plain C++ (no VTK types in its interfaces),
# and the VTK-side rooms: the field adapter (FlowVolumeDataSetField with its
# pieces FlowVolumeCell*, *CompositeField, *CurvilinearField, *GeometryChecks,
# *FaceTable, *Hexahedron, *LocatorField, *StructuredFields,
# *UnstructuredField), FlowVolumeOutput, FlowVolumeParallel,
# FlowVolumePreparedField and FlowVolumeSeedPolyData. docs/architecture.md
# maps them.
set(sources
  FlowVolumeAutomatic.cxx
  FlowVolumeBuilder.cxx
  FlowVolumeCellChecks.cxx
  FlowVolumeCellSolver.cxx
  FlowVolumeCellTypeRules.cxx
  FlowVolumeCollectiveAdvection.cxx
  FlowVolumeCollectiveField.cxx
  FlowVolumeCompositeField.cxx
  FlowVolumeCurvilinearField.cxx
  FlowVolumeDirection.cxx
  FlowVolumeFaceTable.cxx
  FlowVolumeDataSetField.cxx
  FlowVolumeFilterChecks.cxx
  FlowVolumeFilterStreak.cxx
  FlowVolumeFilterTime.cxx
  FlowVolumeFront.cxx
  FlowVolumeGeometryChecks.cxx
  FlowVolumeIntegrator.cxx
  FlowVolumeLayer.cxx
  FlowVolumeLocatorField.cxx
  FlowVolumeOutput.cxx
  FlowVolumeParallel.cxx
  FlowVolumeParticlePool.cxx
  FlowVolumePlanarField.cxx
  FlowVolumePreparedField.cxx
  FlowVolumeRun.cxx
  FlowVolumeSeed.cxx
  FlowVolumeSeedPolyData.cxx
  FlowVolumeSlab.cxx
  FlowVolumeStreak.cxx
  FlowVolumeStreakRefine.cxx
  FlowVolumeStreakSession.cxx
  FlowVolumeStreakWrite.cxx
  FlowVolumeStructuredFields.cxx
  FlowVolumeTemporalField.cxx
  FlowVolumeTimeWalk.cxx
  FlowVolumeUnstructuredField.cxx
  FlowVolumeVectorChoice.cxx)
set(private_headers
  FlowVolumeAnalyticFlows.h
  FlowVolumeAutomatic.h
  FlowVolumeBuffer.h
  FlowVolumeBuilder.h
  FlowVolumeBuilderOptions.h
  FlowVolumeCellChecks.h
  FlowVolumeCellSolver.h
  FlowVolumeCellTypeRules.h
  FlowVolumeCollectiveAdvection.h
  FlowVolumeCollectiveField.h
  FlowVolumeCompositeField.h
  FlowVolumeCurvilinearField.h
  FlowVolumeDirection.h
  FlowVolumeFaceTable.h
  FlowVolumeDataSetField.h
  FlowVolumeDataSetFieldInternals.h
  FlowVolumeField.h
  FlowVolumeForEachDataSet.h
  FlowVolumeFilterRunContext.h
  FlowVolumeFilterStreak.h
  FlowVolumeFront.h
  FlowVolumeGeometry.h
  FlowVolumeGeometryChecks.h
  FlowVolumeHexahedron.h
  FlowVolumeIntegrator.h
  FlowVolumeLayer.h
  FlowVolumeLocatorField.h
  FlowVolumeOutput.h
  FlowVolumeParallel.h
  FlowVolumeParticlePool.h
  FlowVolumePlanarField.h
  FlowVolumePreparedField.h
  FlowVolumeRun.h
  FlowVolumeSeed.h
  FlowVolumeWarnOnce.h
  FlowVolumeSeedPolyData.h
  FlowVolumeSlab.h
  FlowVolumeStreak.h
  FlowVolumeStreakInternals.h
  FlowVolumeStreakSession.h
  FlowVolumeStructuredFields.h
  FlowVolumeTemporalField.h
  FlowVolumeTimeWalk.h
  FlowVolumeUnstructuredField.h
  FlowVolumeVectorChoice.h)

vtk_module_add_module(FlowVolumes::Filters
  CLASSES ${classes}
  SOURCES ${sources}
  PRIVATE_HEADERS ${private_headers})
