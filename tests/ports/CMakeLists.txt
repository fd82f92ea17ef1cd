# firmware/ports/linux: the lockstep bus of vs-controller (label unit).
vservo_add_test(lockstep_bus_test lockstep_bus_test.cpp LABEL unit LIBS vservo::linux_port)
# Its configuration file (docs/controller.md).
vservo_add_test(controller_settings_test controller_settings_test.cpp LABEL unit LIBS vservo::linux_port)
target_compile_definitions(controller_settings_test PRIVATE VSERVO_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/settings"
  VSERVO_VIPER850_YAML="${PROJECT_SOURCE_DIR}/hal/simulated_arm/viper850.yaml")

# vs-controller and vs-tracker on a machine without CAN: usage, files, the interface (label tools).
add_test(NAME vs_processes_cli COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/vs_processes_cli_test.py
  ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR}/scenarios)
set_tests_properties(vs_processes_cli PROPERTIES LABELS tools)

# A lockstep capture of the §2.2.1 HIL run (its first 40 images, tests/data/replay) replayed into
# vs-controller with the default configuration gives the captured controller frames bit for bit
# (label tools); scripts/test.sh replays the same file into the aarch64 build under QEMU.
add_test(NAME vs_controller_replays_a_lockstep_capture COMMAND vs-controller
  --replay ${PROJECT_SOURCE_DIR}/tests/data/replay/lockstep_paper_2_2_1.log
  --config ${PROJECT_SOURCE_DIR}/firmware/ports/linux/sitl.yaml --key ${PROJECT_SOURCE_DIR}/tests/data/keys/test.key --quiet)
set_tests_properties(vs_controller_replays_a_lockstep_capture PROPERTIES LABELS tools)
