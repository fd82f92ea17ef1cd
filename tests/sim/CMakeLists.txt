# Tests of sim/arm/: kinematics against finite differences and closed forms, the camera-twist
# resolver, the simulated arm behind the HAL, and its parameter file.
vservo_add_test(arm_kinematics_test arm_kinematics_test.cpp LABEL sim LIBS vservo::sim_arm)
vservo_add_test(camera_velocity_resolver_test camera_velocity_resolver_test.cpp LABEL sim LIBS vservo::sim_arm)
vservo_add_test(simulated_arm_test simulated_arm_test.cpp LABEL sim LIBS vservo::sim_arm)
vservo_add_test(arm_parameters_test arm_parameters_test.cpp LABEL sim LIBS vservo::sim_arm)
target_compile_definitions(arm_parameters_test PRIVATE VSERVO_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}")
vservo_add_test(lockstep_arm_test lockstep_arm_test.cpp LABEL sim LIBS vservo::sim_arm)
