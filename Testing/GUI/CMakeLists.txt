# GUI test: a ParaView XML event recording played by the paraview client
# (under the X server of the test command). Failed events and image
# differences do not change paraview's exit code in 5.11, so the test also
# fails on their messages.
find_program(FLOWVOLUMES_PARAVIEW NAMES paraview HINTS "${ParaView_PREFIX_PATH}/bin")
if (FLOWVOLUMES_PARAVIEW)
  set(BASELINE "${PROJECT_SOURCE_DIR}/Testing/Data/Baseline")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/FlowVolumeGUI.xml")
  file(READ "${CMAKE_CURRENT_SOURCE_DIR}/FlowVolumeGUI.xml" gui_events)
  string(REPLACE "$BASELINE" "${BASELINE}" gui_events "${gui_events}")
  file(GENERATE OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/FlowVolumeGUI.xml" CONTENT "${gui_events}")
  add_test(NAME FlowVolumes.GUI.FlowVolume
    COMMAND "${FLOWVOLUMES_PARAVIEW}" --dr
      "--test-script=${CMAKE_CURRENT_BINARY_DIR}/FlowVolumeGUI.xml"
      "--test-directory=${CMAKE_BINARY_DIR}/Testing/Temporary" --exit)
  set_tests_properties(FlowVolumes.GUI.FlowVolume PROPERTIES
    ENVIRONMENT "PV_PLUGIN_PATH=$<TARGET_FILE_DIR:FlowVolumes>"
    FAIL_REGULAR_EXPRESSION "event FAILED;Couldn't find object;ImageNotFound"
    TIMEOUT 300
    RUN_SERIAL ON
    LABELS "FlowVolumes;GUI;ParaView")

  # Bad input in the GUI path: the error must reach the output, and the
  # pipeline must go on to draw a good flow volume.
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
    "${CMAKE_CURRENT_SOURCE_DIR}/FlowVolumeGUIBadInput.xml")
  file(READ "${CMAKE_CURRENT_SOURCE_DIR}/FlowVolumeGUIBadInput.xml" gui_bad_events)
  string(REPLACE "$BASELINE" "${BASELINE}" gui_bad_events "${gui_bad_events}")
  file(GENERATE OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/FlowVolumeGUIBadInput.xml"
    CONTENT "${gui_bad_events}")
  add_test(NAME FlowVolumes.GUI.BadInput
    COMMAND "${FLOWVOLUMES_PARAVIEW}" --dr
      "--test-script=${CMAKE_CURRENT_BINARY_DIR}/FlowVolumeGUIBadInput.xml"
      "--test-directory=${CMAKE_BINARY_DIR}/Testing/Temporary" --exit)
  set_tests_properties(FlowVolumes.GUI.BadInput PROPERTIES
    ENVIRONMENT "PV_PLUGIN_PATH=$<TARGET_FILE_DIR:FlowVolumes>"
    PASS_REGULAR_EXPRESSION "the seed lies entirely outside the field"
    FAIL_REGULAR_EXPRESSION "event FAILED;Couldn't find object;ImageNotFound"
    TIMEOUT 300
    RUN_SERIAL ON
    LABELS "FlowVolumes;GUI;ParaView")
endif ()
