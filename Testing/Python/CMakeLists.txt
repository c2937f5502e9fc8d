# Python tests: plain VTK Python (the wrapped modules) and pvpython (the plugin).
# Everything runs under the X server the test command provides (xvfb-run).
set(flowvolumes_python_dir "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/python3/dist-packages")
set(FLOWVOLUMES_DATA_DIR_PY "${FLOWVOLUMES_DATA_DIR}")

# flowvolumes_add_python_test(<name> <labels> <script> [args...]): the script
# under the Python that imports the wrapped modules.
function (flowvolumes_add_python_test name labels script)
  add_test(NAME "${name}" COMMAND "${Python3_EXECUTABLE}" "${script}" ${ARGN})
  set_tests_properties("${name}" PROPERTIES
    ENVIRONMENT "PYTHONPATH=${flowvolumes_python_dir}"
    TIMEOUT 300
    LABELS "${labels}")
endfunction ()

# flowvolumes_add_pvpython_test(<name> <labels> <script> [args...]): the script
# under pvpython, offscreen.
function (flowvolumes_add_pvpython_test name labels script)
  add_test(NAME "${name}"
    COMMAND "${FLOWVOLUMES_PVPYTHON}" --force-offscreen-rendering "${script}" ${ARGN})
  set_tests_properties("${name}" PROPERTIES
    TIMEOUT 300
    LABELS "${labels}")
endfunction ()

if (FLOWVOLUMES_WRAP_PYTHON AND TARGET VTK::Python)
  find_package(Python3 COMPONENTS Interpreter REQUIRED)
  flowvolumes_add_python_test(FlowVolumes.Python.VTK "FlowVolumes;Python"
    "${CMAKE_CURRENT_SOURCE_DIR}/TestVTKPython.py")
  flowvolumes_add_python_test(FlowVolumes.Python.BadInput "FlowVolumes;Python"
    "${CMAKE_CURRENT_SOURCE_DIR}/TestBadInput.py")
  # The scales from the field (automatic time step and steps, the seed moved
  # into the flow, the work budget) against closed-form answers.
  flowvolumes_add_python_test(FlowVolumes.Python.Automatic "FlowVolumes;Python"
    "${CMAKE_CURRENT_SOURCE_DIR}/TestAutomatic.py")
  # Backward and both-direction flow volumes against independent answers.
  flowvolumes_add_python_test(FlowVolumes.Python.Direction "FlowVolumes;Python"
    "${CMAKE_CURRENT_SOURCE_DIR}/TestDirection.py")
  # Which vectors are followed (a velocity by name before others; warnings),
  # with the real PLOT3D reader where the data is.
  flowvolumes_add_python_test(FlowVolumes.Python.VectorChoice "FlowVolumes;Python"
    "${CMAKE_CURRENT_SOURCE_DIR}/TestVectorChoice.py" "${FLOWVOLUMES_DATA_DIR}")
  # Fields without thickness: the errors, and SlabThickness against closed forms.
  flowvolumes_add_python_test(FlowVolumes.Python.FlatFields "FlowVolumes;Python"
    "${CMAKE_CURRENT_SOURCE_DIR}/TestFlatFields.py")
  # Vertex, line and surface cells in a 3D grid answer no samples.
  flowvolumes_add_python_test(FlowVolumes.Python.MixedDimensions "FlowVolumes;Python"
    "${CMAKE_CURRENT_SOURCE_DIR}/TestMixedDimensions.py")
  # Path volumes of time series: the closed form of a rotation whose rate is
  # linear in time, the steps asked for, the reuse, the errors.
  flowvolumes_add_python_test(FlowVolumes.Python.TimeSeries "FlowVolumes;Python"
    "${CMAKE_CURRENT_SOURCE_DIR}/TestTimeSeries.py")
  # Streak volumes: frames played forward against the closed form of the
  # unsteady rotation, each equal to a fresh build, flat work per frame, the
  # rebuilds, a time series in memory within the interpolation bound, errors.
  flowvolumes_add_python_test(FlowVolumes.Python.StreakVolume "FlowVolumes;Python"
    "${CMAKE_CURRENT_SOURCE_DIR}/TestStreakVolume.py")
  # The benchmarks in their quick configurations, so the scripts keep working
  # (they print figures; nothing about time is asserted).
  flowvolumes_add_python_test(FlowVolumes.Benchmark.FilterQuick "FlowVolumes;Benchmark"
    "${PROJECT_SOURCE_DIR}/Benchmarks/bench_filter.py" --quick)
  flowvolumes_add_python_test(FlowVolumes.Benchmark.UnstructuredQuick "FlowVolumes;Benchmark"
    "${PROJECT_SOURCE_DIR}/Benchmarks/bench_filter.py" --unstructured --quick --repeats 1)
  flowvolumes_add_python_test(FlowVolumes.Benchmark.MapperQuick "FlowVolumes;Benchmark"
    "${PROJECT_SOURCE_DIR}/Benchmarks/bench_mapper.py" --quick)
  flowvolumes_add_python_test(FlowVolumes.Benchmark.TranslucentQuick "FlowVolumes;Benchmark"
    "${PROJECT_SOURCE_DIR}/Benchmarks/bench_translucent.py" --quick)
  flowvolumes_add_python_test(FlowVolumes.Benchmark.StreakQuick "FlowVolumes;Benchmark"
    "${PROJECT_SOURCE_DIR}/Benchmarks/bench_streak.py" --quick)
  # Path volumes against vtkParticlePathFilter, quick: besides the figures it
  # asserts both advance every seed vertex over every interval and end at the
  # same points within the peer's float32 rounding.
  flowvolumes_add_python_test(FlowVolumes.Benchmark.PathQuick "FlowVolumes;Benchmark"
    "${PROJECT_SOURCE_DIR}/Benchmarks/bench_path.py" --quick)
  # VTK's projected tetrahedra set up as the smoke's peer (fvbench.peer_volume)
  # draw the same optical depth as the exact ray integral on a slab, a tet and
  # a flow volume, and the old set-up does not (the peer's own convention).
  flowvolumes_add_python_test(FlowVolumes.Benchmark.PeerConvention "FlowVolumes;Benchmark"
    "${PROJECT_SOURCE_DIR}/Benchmarks/peer_convention.py" --quick --check)
  # The work-precision report, smoke configuration: every section runs and its
  # exact-answer checks (convergence, errors against closed forms) must hold.
  flowvolumes_add_python_test(FlowVolumes.Benchmark.WorkPrecisionSmoke "FlowVolumes;Benchmark"
    "${PROJECT_SOURCE_DIR}/Benchmarks/work_precision.py" --smoke
    --output "${CMAKE_CURRENT_BINARY_DIR}/work-precision-smoke")
endif ()

find_program(FLOWVOLUMES_PVPYTHON NAMES pvpython HINTS "${ParaView_PREFIX_PATH}/bin")
if (FLOWVOLUMES_PVPYTHON)
  flowvolumes_add_pvpython_test(FlowVolumes.Python.PVPython "FlowVolumes;Python;ParaView"
    "${CMAKE_CURRENT_SOURCE_DIR}/TestPVPython.py" "$<TARGET_FILE:FlowVolumes>"
    "${PROJECT_SOURCE_DIR}/Testing/Data/Baseline" "${CMAKE_BINARY_DIR}/Testing/Temporary")
  flowvolumes_add_pvpython_test(FlowVolumes.Python.MainJob "FlowVolumes;Python;ParaView"
    "${PROJECT_SOURCE_DIR}/Examples/tornado.py" --plugin "$<TARGET_FILE:FlowVolumes>"
    --output "${CMAKE_CURRENT_BINARY_DIR}/main-job" --small)
  # The Vectors property's default (a velocity by name) and SlabThickness in ParaView.
  flowvolumes_add_pvpython_test(FlowVolumes.Python.PVFieldInput "FlowVolumes;Python;ParaView"
    "${CMAKE_CURRENT_SOURCE_DIR}/TestPVFieldInput.py" "$<TARGET_FILE:FlowVolumes>"
    "${FLOWVOLUMES_DATA_DIR}")
  # The first Apply: every default, on the real datasets (those present) and
  # on a field scaled by 1e-3 and 1e3 in space and speed: each flow volume
  # reaches 10% of the diagonal, stays in the field, shows as smoke; the
  # scaled ones alike.
  flowvolumes_add_pvpython_test(FlowVolumes.Python.Defaults "FlowVolumes;Python;ParaView"
    "${PROJECT_SOURCE_DIR}/Examples/defaults.py" --plugin "$<TARGET_FILE:FlowVolumes>"
    --data "${FLOWVOLUMES_DATA_DIR_PY}" --output "${CMAKE_CURRENT_BINARY_DIR}/defaults"
    --size 320 240 --check)
  set_tests_properties(FlowVolumes.Python.Defaults PROPERTIES TIMEOUT 900)
  # A failed run draws nothing; the next good run draws its own smoke.
  flowvolumes_add_pvpython_test(FlowVolumes.Python.FailedRun "FlowVolumes;Python;ParaView"
    "${CMAKE_CURRENT_SOURCE_DIR}/TestPVFailedRun.py" "$<TARGET_FILE:FlowVolumes>")
  # Defaults draw one-colour smoke (no legend); interaction above the LOD
  # threshold draws the same smoke.
  flowvolumes_add_pvpython_test(FlowVolumes.Python.Interaction "FlowVolumes;Python;ParaView"
    "${CMAKE_CURRENT_SOURCE_DIR}/TestPVInteraction.py" "$<TARGET_FILE:FlowVolumes>")
  # A time series on disk (.pvd and .series) read by ParaView's readers: the
  # path volume against the closed form, the two files alike.
  flowvolumes_add_pvpython_test(FlowVolumes.Python.PVTimeSeries "FlowVolumes;Python;ParaView"
    "${CMAKE_CURRENT_SOURCE_DIR}/TestPVTimeSeries.py" "$<TARGET_FILE:FlowVolumes>"
    "${CMAKE_BINARY_DIR}/Testing/Temporary/pv-time-series")
  # A streak volume of a .pvd series played by the animation: the in-memory
  # series bit for bit, advanced frame by frame, near the closed form.
  flowvolumes_add_pvpython_test(FlowVolumes.Python.PVStreak "FlowVolumes;Python;ParaView"
    "${CMAKE_CURRENT_SOURCE_DIR}/TestPVStreak.py" "$<TARGET_FILE:FlowVolumes>"
    "${CMAKE_BINARY_DIR}/Testing/Temporary/pv-streak")
  # The filter made before its input ran (pvpython): vectors chosen, the
  # automatic seed radius, the same flow volume as after UpdatePipeline.
  flowvolumes_add_pvpython_test(FlowVolumes.Python.PVNoUpdate "FlowVolumes;Python;ParaView"
    "${CMAKE_CURRENT_SOURCE_DIR}/TestPVNoUpdate.py" "$<TARGET_FILE:FlowVolumes>"
    "${CMAKE_CURRENT_SOURCE_DIR}")
  # Growing smoke follows the view time: no filter run, no upload.
  flowvolumes_add_pvpython_test(FlowVolumes.Python.PVGrowth "FlowVolumes;Python;ParaView"
    "${CMAKE_CURRENT_SOURCE_DIR}/TestPVGrowth.py" "$<TARGET_FILE:FlowVolumes>"
    "${flowvolumes_python_dir}")
  # The shipped state file loads.
  flowvolumes_add_pvpython_test(FlowVolumes.Python.StateFile "FlowVolumes;Python;ParaView"
    "${CMAKE_CURRENT_SOURCE_DIR}/TestPVState.py" "$<TARGET_FILE:FlowVolumes>"
    "${PROJECT_SOURCE_DIR}/Examples/tornado.pvsm")
  # Distributed runs: pvbatch on 2 and 3 MPI ranks against the serial run.
  find_program(FLOWVOLUMES_MPIRUN NAMES mpirun mpiexec)
  find_program(FLOWVOLUMES_PVBATCH NAMES pvbatch HINTS "${ParaView_PREFIX_PATH}/bin")
  if (FLOWVOLUMES_MPIRUN AND FLOWVOLUMES_PVBATCH AND TARGET VTK::Python)
    foreach (case IN ITEMS tornado combustor gap pvserver dense tetra)
      flowvolumes_add_python_test(FlowVolumes.Python.MPI.${case} "FlowVolumes;Python;ParaView;MPI"
        "${CMAKE_CURRENT_SOURCE_DIR}/TestMPI.py" "${FLOWVOLUMES_PVBATCH}" "${FLOWVOLUMES_MPIRUN}"
        "$<TARGET_FILE:FlowVolumes>" "${CMAKE_BINARY_DIR}/Testing/Temporary/mpi-${case}" ${case}
        "${FLOWVOLUMES_DATA_DIR}")
    endforeach ()
    # A path volume of a .pvd time series on 2 ranks equals the serial one.
    flowvolumes_add_python_test(FlowVolumes.Python.MPI.TimeSeries "FlowVolumes;Python;ParaView;MPI"
      "${CMAKE_CURRENT_SOURCE_DIR}/TestMPITimeSeries.py" "${FLOWVOLUMES_PVBATCH}"
      "${FLOWVOLUMES_MPIRUN}" "$<TARGET_FILE:FlowVolumes>"
      "${CMAKE_BINARY_DIR}/Testing/Temporary/mpi-time-series")
    # A streak volume of a .pvd series on 2 ranks, 7 frames forward, equals the serial one.
    flowvolumes_add_python_test(FlowVolumes.Python.MPI.Streak "FlowVolumes;Python;ParaView;MPI"
      "${CMAKE_CURRENT_SOURCE_DIR}/TestMPIStreak.py" "${FLOWVOLUMES_PVBATCH}"
      "${FLOWVOLUMES_MPIRUN}" "$<TARGET_FILE:FlowVolumes>"
      "${CMAKE_BINARY_DIR}/Testing/Temporary/mpi-streak")
    # Bad input on 2 ranks: every rank returns the same error, within a time limit.
    flowvolumes_add_python_test(FlowVolumes.Python.MPI.BadInput "FlowVolumes;Python;ParaView;MPI"
      "${CMAKE_CURRENT_SOURCE_DIR}/TestMPIBadInput.py" "${FLOWVOLUMES_PVBATCH}"
      "${FLOWVOLUMES_MPIRUN}" "${flowvolumes_python_dir}"
      "${CMAKE_BINARY_DIR}/Testing/Temporary/mpi-bad-input" "$<TARGET_FILE:FlowVolumes>")
    # The parallel benchmark, tornado on 1 and 2 ranks: keeps the script working.
    flowvolumes_add_python_test(FlowVolumes.Benchmark.MPIQuick "FlowVolumes;Benchmark;MPI"
      "${PROJECT_SOURCE_DIR}/Benchmarks/bench_mpi.py" --plugin "$<TARGET_FILE:FlowVolumes>"
      --cases tornado --ranks 1 2)
  endif ()
  # The interactive-loop benchmark, quick mode: keeps the script working.
  flowvolumes_add_pvpython_test(FlowVolumes.Benchmark.InteractiveQuick
    "FlowVolumes;Benchmark;ParaView"
    "${PROJECT_SOURCE_DIR}/Benchmarks/bench_interactive.py" --plugin "$<TARGET_FILE:FlowVolumes>"
    --quick)
endif ()
