# Rendering tests: need an X server (the test command runs CTest under xvfb-run);
# they return 125 (skipped) when the OpenGL context lacks a feature.
set(tests
  TestFlowVolumeMapperBadInput
  TestFlowVolumeMapperGrowth
  TestFlowVolumeMapperMemory
  TestFlowVolumeMapperReference
  TestFlowVolumeMapperScenes
  TestFlowVolumeMapperStability
  TestFlowVolumeMapperTranslucent
  TestFlowVolumeMapperFuzz
  TestFlowVolumeTetMesh)
set(test_sources)
foreach (t IN LISTS tests)
  list(APPEND test_sources ${t}.cxx)
endforeach ()
create_test_sourcelist(driver_sources FlowVolumesRenderingTests.cxx ${test_sources})
add_executable(FlowVolumesRenderingTests ${driver_sources})
target_link_libraries(FlowVolumesRenderingTests
  PRIVATE
    FlowVolumes::Filters
    FlowVolumes::Rendering
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::FiltersGeneral
    VTK::FiltersSources
    VTK::ImagingCore
    VTK::IOImage
    VTK::RenderingCore
    VTK::RenderingOpenGL2
    VTK::TestingRendering
    VTK::InteractionStyle)
vtk_module_autoinit(TARGETS FlowVolumesRenderingTests
  MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)
# The fuzz shares its random inputs with the filter fuzz (Testing/Cxx); the
# message observer is shared with the C++ tests (Testing/Common);
# TestFlowVolumeTetMesh reads the mapper's CPU side (a private header).
target_include_directories(FlowVolumesRenderingTests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}"
  "${CMAKE_CURRENT_SOURCE_DIR}/../Cxx" "${CMAKE_CURRENT_SOURCE_DIR}/../Common"
  "${PROJECT_SOURCE_DIR}/Rendering")

set(baselines "${CMAKE_CURRENT_SOURCE_DIR}/../Data/Baseline")
# GL-free: runs without a display.
add_test(NAME FlowVolumes.Rendering.TestFlowVolumeTetMesh
  COMMAND FlowVolumesRenderingTests TestFlowVolumeTetMesh)
set_tests_properties(FlowVolumes.Rendering.TestFlowVolumeTetMesh PROPERTIES
  LABELS "FlowVolumes;Rendering")
add_test(NAME FlowVolumes.Rendering.TestFlowVolumeMapperReference
  COMMAND FlowVolumesRenderingTests TestFlowVolumeMapperReference)
set(scenes exact exptexture linearalpha opaque parallel inside compressible puffs
  growth-early growth-late growth-puffs)
# Growing smoke against the exact clipped ray integral, in every mode.
add_test(NAME FlowVolumes.Rendering.TestFlowVolumeMapperGrowth
  COMMAND FlowVolumesRenderingTests TestFlowVolumeMapperGrowth)
add_test(NAME FlowVolumes.Rendering.TestFlowVolumeMapperBadInput
  COMMAND FlowVolumesRenderingTests TestFlowVolumeMapperBadInput)
add_test(NAME FlowVolumes.Rendering.TestFlowVolumeMapperStability
  COMMAND FlowVolumesRenderingTests TestFlowVolumeMapperStability)
add_test(NAME FlowVolumes.Rendering.TestFlowVolumeMapperMemory
  COMMAND FlowVolumesRenderingTests TestFlowVolumeMapperMemory)
# 200 seeded cases (seeds 1..200).
add_test(NAME FlowVolumes.Rendering.TestFlowVolumeMapperFuzz
  COMMAND FlowVolumesRenderingTests TestFlowVolumeMapperFuzz 200 1)
set(rendering_tests FlowVolumes.Rendering.TestFlowVolumeMapperReference
  FlowVolumes.Rendering.TestFlowVolumeMapperGrowth
  FlowVolumes.Rendering.TestFlowVolumeMapperFuzz
  FlowVolumes.Rendering.TestFlowVolumeMapperBadInput
  FlowVolumes.Rendering.TestFlowVolumeMapperMemory
  FlowVolumes.Rendering.TestFlowVolumeMapperStability)
foreach (scene IN LISTS scenes)
  add_test(NAME FlowVolumes.Rendering.Scene.${scene}
    COMMAND FlowVolumesRenderingTests TestFlowVolumeMapperScenes ${scene}
      -V "${baselines}/TestFlowVolumeMapper_${scene}.png" -T "${CMAKE_BINARY_DIR}/Testing/Temporary")
  list(APPEND rendering_tests FlowVolumes.Rendering.Scene.${scene})
endforeach ()
# A translucent plane crossing the smoke, per mode, with ParaView's default
# depth peeling (+ peeling for volumes), without peeling, and with peeling
# but not for volumes, against the exact interleaved reference; Exact +
# peeling also against a baseline.
foreach (mode IN ITEMS exact exptexture linearalpha)
  foreach (peel IN ITEMS peel plain novolumes)
    set(name FlowVolumes.Rendering.Translucent.${mode}.${peel})
    set(extra)
    if (mode STREQUAL "exact" AND peel STREQUAL "peel")
      set(extra -V "${baselines}/TestFlowVolumeMapper_translucent.png"
        -T "${CMAKE_BINARY_DIR}/Testing/Temporary")
    endif ()
    add_test(NAME ${name}
      COMMAND FlowVolumesRenderingTests TestFlowVolumeMapperTranslucent ${mode} ${peel} ${extra})
    list(APPEND rendering_tests ${name})
    # The same with the renderer's FXAA (a ParaView view setting).
    add_test(NAME ${name}.fxaa
      COMMAND FlowVolumesRenderingTests TestFlowVolumeMapperTranslucent ${mode} ${peel} fxaa)
    list(APPEND rendering_tests ${name}.fxaa)
    # And in an 8-sample window (ParaView's view property MultiSamples).
    add_test(NAME ${name}.msaa
      COMMAND FlowVolumesRenderingTests TestFlowVolumeMapperTranslucent ${mode} ${peel} msaa)
    list(APPEND rendering_tests ${name}.msaa)
    # And with the plane inside a vtkProp handing it its keys, as widget
    # representations do.
    if (mode STREQUAL "exact")
      add_test(NAME ${name}.wrapped
        COMMAND FlowVolumesRenderingTests TestFlowVolumeMapperTranslucent ${mode} ${peel} wrapped)
      list(APPEND rendering_tests ${name}.wrapped)
    endif ()
  endforeach ()
endforeach ()
foreach (t IN LISTS rendering_tests)
  set_tests_properties(${t} PROPERTIES
    SKIP_RETURN_CODE 125
    TIMEOUT 300
    LABELS "FlowVolumes;Rendering")
endforeach ()
