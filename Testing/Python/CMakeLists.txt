# Python tests: plain VTK Python (the wrapped modules) and pvpython (the plugin).
# Everything runs under the X server the test command provides (xvfb-run).
set(flowvolumes_python_dir "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/python3/dist-packages")
set(FLOWVOLUMES_DATA_DIR_PY "${FLOWVOLUMES_DATA_DIR}")

if (FLOWVOLUMES_WRAP_PYTHON AND TARGET VTK::Python)
  find_package(Python3 COMPONENTS Interpreter REQUIRED)
  add_test(NAME FlowVolumes.Python.VTK
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestVTKPython.py")
  set_tests_properties(FlowVolumes.Python.VTK PROPERTIES
    ENVIRONMENT "PYTHONPATH=${flowvolumes_python_dir}"
    TIMEOUT 300
    LABELS "FlowVolumes;Python")
endif ()

find_program(FLOWVOLUMES_PVPYTHON NAMES pvpython HINTS "${ParaView_PREFIX_PATH}/bin")
if (FLOWVOLUMES_PVPYTHON)
  add_test(NAME FlowVolumes.Python.PVPython
    COMMAND "${FLOWVOLUMES_PVPYTHON}" --force-offscreen-rendering
      "${CMAKE_CURRENT_SOURCE_DIR}/TestPVPython.py" "$<TARGET_FILE:FlowVolumes>"
      "${PROJECT_SOURCE_DIR}/Testing/Data/Baseline" "${CMAKE_BINARY_DIR}/Testing/Temporary")
  set_tests_properties(FlowVolumes.Python.PVPython PROPERTIES
    TIMEOUT 300
    LABELS "FlowVolumes;Python;ParaView")
  add_test(NAME FlowVolumes.Python.MainJob
    COMMAND "${FLOWVOLUMES_PVPYTHON}" --force-offscreen-rendering
      "${PROJECT_SOURCE_DIR}/Examples/tornado.py" --plugin "$<TARGET_FILE:FlowVolumes>"
      --output "${CMAKE_CURRENT_BINARY_DIR}/main-job" --small)
  set_tests_properties(FlowVolumes.Python.MainJob PROPERTIES
    TIMEOUT 300
    LABELS "FlowVolumes;Python;ParaView")
endif ()

# The filter benchmark in its quick configuration, so the script keeps working
# (it prints figures; nothing about time is asserted).
if (FLOWVOLUMES_WRAP_PYTHON AND TARGET VTK::Python)
  add_test(NAME FlowVolumes.Benchmark.FilterQuick
    COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/Benchmarks/bench_filter.py" --quick)
  set_tests_properties(FlowVolumes.Benchmark.FilterQuick PROPERTIES
    ENVIRONMENT "PYTHONPATH=${flowvolumes_python_dir}"
    TIMEOUT 300
    LABELS "FlowVolumes;Benchmark")
endif ()

# The mapper benchmark in its quick configuration (prints figures only).
if (FLOWVOLUMES_WRAP_PYTHON AND TARGET VTK::Python)
  add_test(NAME FlowVolumes.Benchmark.MapperQuick
    COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/Benchmarks/bench_mapper.py" --quick)
  set_tests_properties(FlowVolumes.Benchmark.MapperQuick PROPERTIES
    ENVIRONMENT "PYTHONPATH=${flowvolumes_python_dir}"
    TIMEOUT 300
    LABELS "FlowVolumes;Benchmark")
endif ()

# The interactive-loop benchmark (pvpython), quick mode: keeps the script working.
if (FLOWVOLUMES_PVPYTHON)
  add_test(NAME FlowVolumes.Benchmark.InteractiveQuick
    COMMAND "${FLOWVOLUMES_PVPYTHON}" --force-offscreen-rendering
      "${PROJECT_SOURCE_DIR}/Benchmarks/bench_interactive.py" --plugin "$<TARGET_FILE:FlowVolumes>" --quick)
  set_tests_properties(FlowVolumes.Benchmark.InteractiveQuick PROPERTIES
    TIMEOUT 300
    LABELS "FlowVolumes;Benchmark;ParaView")
endif ()

# The shipped state file loads.
if (FLOWVOLUMES_PVPYTHON)
  add_test(NAME FlowVolumes.Python.StateFile
    COMMAND "${FLOWVOLUMES_PVPYTHON}" --force-offscreen-rendering
      "${CMAKE_CURRENT_SOURCE_DIR}/TestPVState.py" "$<TARGET_FILE:FlowVolumes>"
      "${PROJECT_SOURCE_DIR}/Examples/tornado.pvsm")
  set_tests_properties(FlowVolumes.Python.StateFile PROPERTIES
    TIMEOUT 300
    LABELS "FlowVolumes;Python;ParaView")
endif ()
