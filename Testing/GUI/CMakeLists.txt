# GUI test: a ParaView XML event recording played by the paraview client
# (under the X server of the test command). Failed events, failed checks
# (pqcheck: "... Expecting: ...") and image differences do not change
# paraview's exit code in 5.11, so the test also fails on their messages.
find_program(FLOWVOLUMES_PARAVIEW NAMES paraview HINTS "${ParaView_PREFIX_PATH}/bin")

# flowvolumes_add_gui_test(<name> <recording.xml> [<pass regex>]): plays the
# recording, with $BASELINE in it replaced by the baseline folder.
function (flowvolumes_add_gui_test name recording)
  set(baseline "${PROJECT_SOURCE_DIR}/Testing/Data/Baseline")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
    "${CMAKE_CURRENT_SOURCE_DIR}/${recording}")
  file(READ "${CMAKE_CURRENT_SOURCE_DIR}/${recording}" events)
  string(REPLACE "$BASELINE" "${baseline}" events "${events}")
  file(GENERATE OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/${recording}" CONTENT "${events}")
  add_test(NAME "${name}"
    COMMAND "${FLOWVOLUMES_PARAVIEW}" --dr
      "--test-script=${CMAKE_CURRENT_BINARY_DIR}/${recording}"
      "--test-directory=${CMAKE_BINARY_DIR}/Testing/Temporary" --exit)
  set_tests_properties("${name}" PROPERTIES
    ENVIRONMENT "PV_PLUGIN_PATH=$<TARGET_FILE_DIR:FlowVolumes>"
    FAIL_REGULAR_EXPRESSION "event FAILED;Couldn't find object;ImageNotFound;Expecting:"
    TIMEOUT 300
    RUN_SERIAL ON
    LABELS "FlowVolumes;GUI;ParaView")
  if (ARGC GREATER 2)
    set_tests_properties("${name}" PROPERTIES PASS_REGULAR_EXPRESSION "${ARGV2}")
  endif ()
endfunction ()

if (FLOWVOLUMES_PARAVIEW)
  flowvolumes_add_gui_test(FlowVolumes.GUI.FlowVolume FlowVolumeGUI.xml)
  # Bad input in the GUI path: the error must reach the output, and the
  # pipeline must go on to draw a good flow volume.
  flowvolumes_add_gui_test(FlowVolumes.GUI.BadInput FlowVolumeGUIBadInput.xml
    "the field has no thickness")
  # The seed sphere widget and a Clip's translucent plane widget over the
  # smoke, ParaView's default depth peeling on.
  flowvolumes_add_gui_test(FlowVolumes.GUI.Widgets FlowVolumeGUIWidgets.xml)
  # An error (Time Step -1) draws no smoke; the next good run draws its own.
  flowvolumes_add_gui_test(FlowVolumes.GUI.ErrorThenGood FlowVolumeGUIErrorThenGood.xml
    "TimeStep must be finite")
  # The widget is the seed: a right-button drag on the sphere scales it.
  flowvolumes_add_gui_test(FlowVolumes.GUI.WidgetDrag FlowVolumeGUIWidgetDrag.xml)
  # The panel shows only the settings that apply (Seed Type, Align Seed With
  # Flow, Integrator, Smoke Puffs).
  flowvolumes_add_gui_test(FlowVolumes.GUI.Panel FlowVolumeGUIPanel.xml)
  # Time: an unsteady Analytic Flow, its time steps in the Time toolbar, the
  # path volume's panel (Start Time), Grow Smoke followed as the animation
  # moves (Next Frame, a typed time step, Last Frame).
  flowvolumes_add_gui_test(FlowVolumes.GUI.Time FlowVolumeGUITime.xml)
endif ()
