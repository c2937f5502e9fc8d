set(classes
  vtkFlowVolumeMapper
  vtkFlowVolumeRayIntegrator)

# Shaders as .glsl files, embedded as strings.
set(shader_files
  glsl/vtkFlowVolumeFaceFS.glsl
  glsl/vtkFlowVolumeFaceVS.glsl
  glsl/vtkFlowVolumeFrontGS.glsl
  glsl/vtkFlowVolumeFrontVS.glsl
  glsl/vtkFlowVolumeGrowthClip.glsl
  glsl/vtkFlowVolumeGrowthCut.glsl
  glsl/vtkFlowVolumeJumpGS.glsl
  glsl/vtkFlowVolumeJumpFS.glsl
  glsl/vtkFlowVolumeJumpVS.glsl
  glsl/vtkFlowVolumeTetVS.glsl
  glsl/vtkFlowVolumeTetGS.glsl
  glsl/vtkFlowVolumeTetFS.glsl
  glsl/vtkFlowVolumeResolveFS.glsl
  glsl/vtkFlowVolumeFrontDepthFS.glsl
  glsl/vtkFlowVolumeSplitFS.glsl
  glsl/vtkFlowVolumeCopyDepthFS.glsl
  glsl/vtkFlowVolumeInterleaveFS.glsl
  glsl/vtkFlowVolumeTau.glsl
  glsl/vtkFlowVolumeRayInTet.glsl)
set(shader_sources)
set(shader_headers)
foreach (file IN LISTS shader_files)
  vtk_encode_string(
    INPUT         "${file}"
    EXPORT_SYMBOL "FLOWVOLUMESRENDERING_NO_EXPORT"
    EXPORT_HEADER "FlowVolumesRenderingModule.h"
    HEADER_OUTPUT header
    SOURCE_OUTPUT source)
  list(APPEND shader_sources ${source})
  list(APPEND shader_headers ${header})
endforeach ()

# The mapper's helpers: plain C++, not wrapped. vtkFlowVolumeTetMesh (with
# the host budget) is the CPU side and includes no OpenGL; the others hold
# the GPU side.
set(sources
  vtkFlowVolumeCompositor.cxx
  vtkFlowVolumeInputChecks.cxx
  vtkFlowVolumeMeshBuffers.cxx
  vtkFlowVolumePeelingSplit.cxx
  vtkFlowVolumeSmokeProgram.cxx
  vtkFlowVolumeTetMesh.cxx
  vtkFlowVolumeTranslucentProps.cxx)
set(private_headers
  vtkFlowVolumeCompositor.h
  vtkFlowVolumeHostBudget.h
  vtkFlowVolumeInputChecks.h
  vtkFlowVolumeMeshBuffers.h
  vtkFlowVolumePeelingSplit.h
  vtkFlowVolumeSmokeProgram.h
  vtkFlowVolumeTetMesh.h
  vtkFlowVolumeTranslucentProps.h)

vtk_module_add_module(FlowVolumes::Rendering
  CLASSES ${classes}
  SOURCES ${sources} ${shader_sources}
  PRIVATE_HEADERS ${private_headers} ${shader_headers})
