# HAL backends. The SocketCAN cases need a CAN interface; without one they print "SKIPPED" and
# CTest reports them as skipped.
vservo_add_test(loopback_bus_test loopback_bus_test.cpp LABEL unit LIBS vservo::hal)
vservo_add_test(candump_log_test candump_log_test.cpp LABEL unit LIBS vservo::hal_linux)
add_executable(socketcan_bus_test socketcan_bus_test.cpp $<TARGET_OBJECTS:vservo_catch_main>)
target_link_libraries(socketcan_bus_test PRIVATE vservo::hal_linux Catch2::Catch2)
vservo_warnings(socketcan_bus_test)
catch_discover_tests(socketcan_bus_test TEST_PREFIX "socketcan_bus_test:"
  PROPERTIES LABELS unit SKIP_REGULAR_EXPRESSION "SKIPPED:")
# SLCAN (the Cortex-M image's bus): codec and device behaviour, on the host.
vservo_add_test(slcan_codec_test slcan_codec_test.cpp LABEL unit LIBS vservo::hal)
vservo_add_test(slcan_bus_test slcan_bus_test.cpp LABEL unit LIBS vservo::hal)
# The acceptance filters, the same cases over every backend that runs without a CAN interface.
vservo_add_test(can_filter_test can_filter_test.cpp LABEL unit LIBS vservo::hal_linux vservo::linux_port)
# The lockstep queue over another bus (the Cortex-M lockstep image's).
vservo_add_test(lockstep_queue_bus_test lockstep_queue_bus_test.cpp LABEL unit LIBS vservo::hal)
# The bus-only arm (the Cortex-M image's, vs-controller's "arm: bus_only").
vservo_add_test(bus_only_arm_test bus_only_arm_test.cpp LABEL unit LIBS vservo::hal)

# The simulated arm backend (hal/simulated_arm): kinematics against finite differences and closed
# forms, the camera-twist resolver, the inverse kinematics, the arm behind the HAL, and its parameter file.
vservo_add_test(arm_kinematics_test arm_kinematics_test.cpp LABEL sim LIBS vservo::hal_simulated_arm)
vservo_add_test(camera_velocity_resolver_test camera_velocity_resolver_test.cpp LABEL sim LIBS vservo::hal_simulated_arm)
vservo_add_test(inverse_kinematics_test inverse_kinematics_test.cpp LABEL sim LIBS vservo::hal_simulated_arm)
vservo_add_test(simulated_arm_test simulated_arm_test.cpp LABEL sim LIBS vservo::hal_simulated_arm)
vservo_add_test(arm_parameters_test arm_parameters_test.cpp LABEL sim LIBS vservo::hal_simulated_arm)
# The source tree's paths only where a test reads its files: an absolute path in a compile command
# makes every clone at another path miss the compiler cache for that file.
target_compile_definitions(arm_parameters_test PRIVATE VSERVO_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}"
  VSERVO_VIPER850_YAML="${PROJECT_SOURCE_DIR}/hal/simulated_arm/viper850.yaml")
vservo_add_test(lockstep_arm_test lockstep_arm_test.cpp LABEL sim LIBS vservo::hal_simulated_arm)

# The YAML-subset reader of hal/posix: the parser's limits and errors, the field-checked reader, and
# the project's own files read as OpenCV's FileStorage read them.
vservo_add_test(yaml_document_test yaml_document_test.cpp LABEL unit LIBS vservo::hal_posix)
vservo_add_test(yaml_field_reader_test yaml_field_reader_test.cpp LABEL unit LIBS vservo::hal_posix)
vservo_add_test(yaml_project_files_test yaml_project_files_test.cpp LABEL unit LIBS vservo::hal_posix opencv_core)
target_compile_definitions(yaml_project_files_test PRIVATE VSERVO_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios"
  VSERVO_VIPER850_YAML="${PROJECT_SOURCE_DIR}/hal/simulated_arm/viper850.yaml"
  VSERVO_SITL_YAML="${PROJECT_SOURCE_DIR}/firmware/ports/linux/sitl.yaml")
# The bus key file and the random sources of the session values.
vservo_add_test(key_file_test key_file_test.cpp LABEL unit LIBS vservo::hal_posix)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/keys)
target_compile_definitions(key_file_test PRIVATE VSERVO_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/keys"
  VSERVO_TEST_KEY="${PROJECT_SOURCE_DIR}/tests/data/keys/test.key")
