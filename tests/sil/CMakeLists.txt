vservo_add_test(scenario_file_test scenario_file_test.cpp LABEL unit LIBS vservo::scenario)
target_compile_definitions(scenario_file_test PRIVATE VSERVO_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios"
  VSERVO_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}")

vservo_add_test(closed_loop_test closed_loop_test.cpp LABEL sil LIBS vservo::sil)
target_compile_definitions(closed_loop_test PRIVATE VSERVO_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")

add_test(NAME vs_sim_cli COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/vs_sim_cli_test.py
  ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR}/scenarios)
set_tests_properties(vs_sim_cli PROPERTIES LABELS tools)

vservo_add_test(simulated_camera_test simulated_camera_test.cpp LABEL sil LIBS vservo::sil)
target_compile_definitions(simulated_camera_test PRIVATE VSERVO_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")

vservo_add_test(in_process_controller_test in_process_controller_test.cpp LABEL sil LIBS vservo::sil)

vservo_add_test(object_motion_test object_motion_test.cpp LABEL unit LIBS vservo::sil)

vservo_add_test(pose_closed_loop_test pose_closed_loop_test.cpp LABEL sil LIBS vservo::sil)
target_compile_definitions(pose_closed_loop_test PRIVATE VSERVO_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")

vservo_add_test(start_distribution_test start_distribution_test.cpp LABEL unit LIBS vservo::sil)

add_test(NAME vs_basin_cli COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/vs_basin_cli_test.py
  ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR}/scenarios)
set_tests_properties(vs_basin_cli PROPERTIES LABELS tools)
