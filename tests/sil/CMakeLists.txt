vservo_add_test(scenario_file_test scenario_file_test.cpp LABEL unit LIBS vservo::scenario vservo::sil)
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

# The basin with the defaults on fixed seeded starts and the 16 calibration errors (36
# closed-loop runs, ~1 min on two cores): label basin too, left out of the sanitizer build, where
# the shorter closed-loop tests run the same code.
add_test(NAME basin_rates COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/basin_rates_test.py
  ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR}/scenarios)
set_tests_properties(basin_rates PROPERTIES LABELS "sil;basin" TIMEOUT 1200)

vservo_add_test(tracked_points_closed_loop_test tracked_points_closed_loop_test.cpp LABEL sil LIBS vservo::sil)
target_compile_definitions(tracked_points_closed_loop_test PRIVATE VSERVO_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios"
  VSERVO_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}")

# Every shipped scenario with the controller in double and in fixed point (30 closed-loop runs; the
# sanitizer build runs the cases of the laws' and trackers' distinct paths, not the [release_only] ones).
vservo_add_test(fixed_point_closed_loop_test fixed_point_closed_loop_test.cpp LABEL sil LIBS vservo::sil)
target_compile_definitions(fixed_point_closed_loop_test PRIVATE VSERVO_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
# The SSD point set over 36 run seeds in the three scalars (108 closed-loop runs, 110 s): label
# basin, as the other distributions over draws, not built with the sanitizers.
if(NOT VSERVO_SANITIZE)
  vservo_add_test(ssd_seed_distribution_test ssd_seed_distribution_test.cpp LABEL basin LIBS vservo::sil)
  target_compile_definitions(ssd_seed_distribution_test PRIVATE VSERVO_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
endif()
