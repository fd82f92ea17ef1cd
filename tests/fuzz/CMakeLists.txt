# The fuzzers (docs/fuzzing.md), built by clang in their own directory (the project may be compiled
# by gcc), each from only the sources it needs, and run for a bounded time: 30 s of fuzzing plus
# its build (seconds for most, up to a minute for the OpenCV readers on a cold cache) within the
# test's timeout. The build directory is shared: a target's objects and binary are its own, so the
# tests may run in parallel.
foreach(target cao sample_assembler controller_input candump slcan scenario camera controller_settings)
  add_test(NAME ${target}_fuzz COMMAND ${PROJECT_SOURCE_DIR}/scripts/fuzz.sh ${CMAKE_BINARY_DIR}/fuzz 30 ${target})
  set_tests_properties(${target}_fuzz PROPERTIES LABELS fuzz TIMEOUT 180 SKIP_RETURN_CODE 77)
endforeach()
# The OpenCV readers' objects take the longest to compile: start them first.
set_tests_properties(scenario_fuzz camera_fuzz PROPERTIES COST 100)
