# The host's pipeline (host/source, host/measurement, host/runner): the run loop's stop rules and
# bus traffic against scripted parts, the measurements behind their interface (label unit).
vservo_add_test(run_loop_test run_loop_test.cpp LABEL unit LIBS vservo::runner)
vservo_add_test(measurement_test measurement_test.cpp LABEL unit LIBS vservo::measurement vservo::sim_scene)
vservo_add_test(tracker_settings_test tracker_settings_test.cpp LABEL unit LIBS vservo::process)
target_compile_definitions(tracker_settings_test PRIVATE VSERVO_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}")
vservo_add_test(run_plots_test run_plots_test.cpp LABEL unit LIBS vservo::runner)
target_compile_definitions(run_plots_test PRIVATE VSERVO_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}")
vservo_add_test(pose_overlay_test pose_overlay_test.cpp LABEL unit LIBS vservo::runner)
target_compile_definitions(pose_overlay_test PRIVATE VSERVO_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}"
  VSERVO_MODEL_DIR="${PROJECT_SOURCE_DIR}/tests/data/models")
vservo_add_test(image_sequence_pattern_test image_sequence_pattern_test.cpp LABEL unit LIBS vservo::source)
target_compile_definitions(image_sequence_pattern_test PRIVATE VSERVO_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}")
