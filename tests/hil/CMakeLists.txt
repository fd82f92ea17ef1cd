# Hardware-in-the-loop tests (label hil): separate processes over a real SocketCAN vcan0, natively
# where the kernel has vcan, else in a QEMU VM (with_vcan.sh, docs/hil.md). TCG emulation is
# CPU-bound, so every hil test runs alone (RUN_SERIAL).
set(VSERVO_HIL AUTO CACHE STRING
  "Register the HIL tests: ON, OFF, or AUTO (ON when with_vcan.sh finds vcan0, or qemu and the VM kernel)")
set_property(CACHE VSERVO_HIL PROPERTY STRINGS AUTO ON OFF)

set(VSERVO_WITH_VCAN ${CMAKE_CURRENT_SOURCE_DIR}/with_vcan.sh)

# vservo_add_hil_test(NAME [TIMEOUT SECONDS] [RUNNER_OPTIONS opt...] COMMAND command [arg...])
# Runs COMMAND through with_vcan.sh with the output directory ${CMAKE_CURRENT_BINARY_DIR}/NAME
# (the VM can write only there and in /tmp). A no-op when the HIL tests are off.
function(vservo_add_hil_test name)
  cmake_parse_arguments(arg "" "TIMEOUT" "RUNNER_OPTIONS;COMMAND" ${ARGN})
  if(NOT VSERVO_HIL_ENABLED)
    return()
  endif()
  if(NOT arg_TIMEOUT)
    set(arg_TIMEOUT 300)
  endif()
  add_test(NAME ${name} COMMAND ${VSERVO_WITH_VCAN} --timeout ${arg_TIMEOUT} ${arg_RUNNER_OPTIONS}
    --out ${CMAKE_CURRENT_BINARY_DIR}/${name} -- ${arg_COMMAND})
  # CTest's own limit only backs up the runner's, which fails with a clear message first.
  math(EXPR ctest_timeout "${arg_TIMEOUT} + 60")
  set_tests_properties(${name} PROPERTIES LABELS hil RUN_SERIAL ON TIMEOUT ${ctest_timeout})
endfunction()

execute_process(COMMAND ${VSERVO_WITH_VCAN} --check OUTPUT_VARIABLE hil_check ERROR_VARIABLE hil_check
  RESULT_VARIABLE hil_check_status OUTPUT_STRIP_TRAILING_WHITESPACE)
if(VSERVO_HIL STREQUAL "AUTO")
  if(hil_check_status EQUAL 0)
    set(VSERVO_HIL_ENABLED ON)
  else()
    set(VSERVO_HIL_ENABLED OFF)
  endif()
else()
  set(VSERVO_HIL_ENABLED ${VSERVO_HIL})
endif()
set(VSERVO_HIL_ENABLED ${VSERVO_HIL_ENABLED} PARENT_SCOPE)
if(VSERVO_HIL_ENABLED)
  message(STATUS "HIL tests (label hil) registered; with_vcan.sh --check: ${hil_check}")
else()
  message(STATUS "HIL tests (label hil) not registered: VSERVO_HIL=${VSERVO_HIL}; with_vcan.sh --check: ${hil_check}")
endif()

# The capture analysis the HIL tests assert with takes the samples the controller's assembler takes
# (no VM needed: it runs on synthetic frames).
add_test(NAME capture_check COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/capture_check_test.py
  ${PROJECT_SOURCE_DIR}/docs/vservo.dbc)
set_tests_properties(capture_check PROPERTIES LABELS tools)
# And checks a sample's MAC as the controller does: every sample of a stream the controller's code
# authenticated checks out, a forgery does not and changes nothing.
add_test(NAME capture_authentication COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/sample_authentication_test.py
  ${PROJECT_SOURCE_DIR}/docs/vservo.dbc ${PROJECT_SOURCE_DIR}/tests/data/replay/lockstep_paper_2_2_1.log
  ${PROJECT_SOURCE_DIR}/tests/data/keys/test.key)
set_tests_properties(capture_authentication PROPERTIES LABELS tools)

# The runner itself: a cansend/candump exchange reaches the host, and exit status, streams, working
# directory and variables come back.
if(VSERVO_HIL_ENABLED)
  foreach(runner_test can_exchange exit_status infrastructure_retry)
    add_test(NAME hil_runner_${runner_test} COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/runner_test.py
      ${runner_test} ${VSERVO_WITH_VCAN} ${CMAKE_CURRENT_BINARY_DIR}/hil_runner_${runner_test} --timeout 240)
    set_tests_properties(hil_runner_${runner_test} PROPERTIES LABELS hil RUN_SERIAL ON TIMEOUT 300)
  endforeach()
endif()

# The SocketCAN backend's cases, which skip without vcan0, all in one VM boot; a skip fails here.
vservo_add_hil_test(hil_socketcan_bus_test COMMAND $<TARGET_FILE:socketcan_bus_test> --use-colour no)
if(VSERVO_HIL_ENABLED)
  set_tests_properties(hil_socketcan_bus_test PROPERTIES FAIL_REGULAR_EXPRESSION "SKIPPED:|No tests ran")
endif()

# The controller and the tracker as two processes over vcan0 (hil_test.py runs the
# runner itself, then checks the outputs on the host). Label hil_processes as well: the debug
# stage leaves them out (ASan under TCG would take tens of minutes for the same coverage the
# release stage gives; their code runs under ASan natively in the SIL and CLI tests).
if(VSERVO_HIL_ENABLED)
  foreach(case "lockstep;hil_lockstep_paper_2_2_1" "images;hil_image_sequence" "free;hil_free_running_50hz"
               "kill;hil_tracker_killed" "inject;hil_injected_frames" "pose_lockstep;hil_pose_lockstep_paper_3"
               "pose_free;hil_pose_free_running" "pose_images;hil_pose_image_sequence"
               "points_images;hil_points_image_sequence")
    list(GET case 0 name)
    list(GET case 1 test)
    add_test(NAME ${test} COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/hil_test.py ${name}
      ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/${test})
    set_tests_properties(${test} PROPERTIES LABELS "hil;hil_processes" RUN_SERIAL ON TIMEOUT 1000)
  endforeach()
endif()

# The fault campaign (docs/safety.md, "Fault campaign"): the point set free-running at 50 Hz once per
# fault — loss, delay, jitter, duplicates and reordering through a relay, the controller's interface
# down, floods, forgeries, stops from another node, the tracker frozen or killed, the controller
# killed and restarted — all in one VM boot; each must converge or end in a latched safe stop within
# its bound, acting on nothing unauthentic. Writes the table docs/safety.md quotes into
# build/tests/hil/hil_fault_campaign/campaign.md.
if(VSERVO_HIL_ENABLED)
  add_test(NAME hil_fault_campaign COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/fault_campaign_test.py
    ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/hil_fault_campaign)
  set_tests_properties(hil_fault_campaign PROPERTIES LABELS "hil;hil_processes;hil_campaign" RUN_SERIAL ON TIMEOUT 1900)
endif()

# The host's controller, in float or fixed point, replaying a capture of the Cortex-M lockstep
# image's closed loop (lockstep_replay.cpp): the reference of the image's velocities in the
# Cortex-M builds' closed-loop test (tests/target/CMakeLists.txt, target_loop_test.py), built here
# whether or not this build registers the HIL tests, since that test runs from the other build.
add_executable(lockstep_replay lockstep_replay.cpp)
target_link_libraries(lockstep_replay PRIVATE vservo::linux_port)
vservo_warnings(lockstep_replay)
