# The controller application against the loopback bus (one process, simulated clock).
vservo_add_test(controller_test controller_test.cpp LABEL unit LIBS vservo::app vservo::hal_linux vservo::host)
# The pose servo's motion compensation in closed loops with a moving object (pure SE(3), no renderer).
vservo_add_test(motion_compensation_test motion_compensation_test.cpp LABEL unit LIBS vservo::app vservo::hal_linux vservo::host)
# The recorded stream and host answer of the target's SLCAN replay test (tests/data/replay/).
vservo_add_test(slcan_replay_reference_test slcan_replay_reference_test.cpp LABEL unit LIBS vservo::app vservo::hal_linux vservo::host)
target_compile_definitions(slcan_replay_reference_test PRIVATE
  VSERVO_REPLAY_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data/replay")
