add_subdirectory(Cxx)
add_subdirectory(Rendering)
add_subdirectory(GUI)
add_subdirectory(Python)

# The C++ layout of .clang-format (VTK's), checked on every tracked source.
find_program(FLOWVOLUMES_CLANG_FORMAT NAMES clang-format clang-format-14)
find_package(Git QUIET)
if (FLOWVOLUMES_CLANG_FORMAT AND GIT_EXECUTABLE AND EXISTS "${PROJECT_SOURCE_DIR}/.git")
  add_test(NAME FlowVolumes.Format
    COMMAND sh -c "\"${GIT_EXECUTABLE}\" ls-files -z '*.h' '*.cxx' | xargs -0 \"${FLOWVOLUMES_CLANG_FORMAT}\" --dry-run --Werror"
    WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
  set_tests_properties(FlowVolumes.Format PROPERTIES LABELS "FlowVolumes;Format")
endif ()
