# C++ tests: one driver, one test per file, no ExternalData.
set(tests
  TestFlowVolumeIntegrator
  TestFlowVolumeDenseOutput
  TestFlowVolumeRotation
  TestFlowVolumeLinear
  TestFlowVolumeDivergenceFree
  TestFlowVolumeFolds
  TestFlowVolumeDataSets
  TestFlowVolumeThreads
  TestFlowVolumeBadInput
  TestFlowVolumeRealData
  TestFlowVolumeStability
  TestFlowVolumeFuzz
  TestFlowVolumeCollective
  TestFlowVolumeAdversarial
  TestFlowVolumeFieldInput
  TestFlowVolumeHigherOrderCells
  TestFlowVolumeBadCells
  TestFlowVolumeFilterFuzz
  TestFlowVolumeTemporalField
  TestFlowVolumePathVolume
  TestFlowVolumeUnsteadySource
  TestFlowVolumeTimeSampling
  TestFlowVolumeStreak
  TestFlowVolumeStreakBudget
  TestFlowVolumeCurvilinearField
  TestFlowVolumeUnstructuredField)

set(test_sources)
foreach (t IN LISTS tests)
  list(APPEND test_sources ${t}.cxx)
endforeach ()
create_test_sourcelist(driver_sources FlowVolumesCxxTests.cxx ${test_sources})
find_package(Threads REQUIRED)
add_executable(FlowVolumesCxxTests ${driver_sources})
target_link_libraries(FlowVolumesCxxTests
  PRIVATE
    FlowVolumes::Filters
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::FiltersCore
    VTK::FiltersExtraction
    VTK::FiltersGeneral
    VTK::FiltersSources
    VTK::IOExodus
    VTK::IOParallel
    VTK::ImagingCore
    Threads::Threads)
target_include_directories(FlowVolumesCxxTests PRIVATE
  "${CMAKE_CURRENT_SOURCE_DIR}"
  "${CMAKE_CURRENT_SOURCE_DIR}/../Common"
  "${PROJECT_SOURCE_DIR}/Filters")

# Real datasets live beside the project (../shared/data); FLOWVOLUMES_DATA_DIR overrides.
set(FLOWVOLUMES_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH
  "Folder with the real CFD datasets (tests that need them skip when absent)")

set(FLOWVOLUMES_TEST_TIMEOUT 300 CACHE STRING "Timeout of each C++ test, in seconds")
# The filter fuzz in CI: 400 seeded cases (seeds 1..400); FLOWVOLUMES_FUZZ_CASES
# in the environment runs more (Scripts/run-sanitizers.sh).
# 60 s a case before it counts as a hang: the slowest takes about 1 s in
# Release alone, but CI runs two tests at once on a loaded machine.
set(TestFlowVolumeFilterFuzz_args 400 1 --time-limit=60)
foreach (t IN LISTS tests)
  add_test(NAME FlowVolumes.Cxx.${t}
    COMMAND FlowVolumesCxxTests ${t} "${FLOWVOLUMES_DATA_DIR}" ${${t}_args})
  set_tests_properties(FlowVolumes.Cxx.${t} PROPERTIES
    SKIP_RETURN_CODE 125
    TIMEOUT ${FLOWVOLUMES_TEST_TIMEOUT}
    LABELS "FlowVolumes;Cxx")
endforeach ()
