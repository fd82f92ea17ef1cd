# firmware/ports/linux: the lockstep bus of vs-controller (label unit).
vservo_add_test(lockstep_bus_test lockstep_bus_test.cpp LABEL unit LIBS vservo::linux_port)
# Its configuration file (docs/controller.md).
vservo_add_test(controller_settings_test controller_settings_test.cpp LABEL unit LIBS vservo::linux_port)
target_compile_definitions(controller_settings_test PRIVATE VSERVO_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/settings")

# vs-controller and vs-tracker on a machine without CAN: usage, files, the interface (label tools).
add_test(NAME vs_processes_cli COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/vs_processes_cli_test.py
  ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR}/scenarios)
set_tests_properties(vs_processes_cli PROPERTIES LABELS tools)
