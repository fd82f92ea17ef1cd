# The fuzzers, built by clang in their own directory (the project may be compiled by gcc) and run
# for a bounded time: 30 s of fuzzing plus a one-file build, within the 90 s the test may take.
add_test(NAME cao_fuzz COMMAND ${PROJECT_SOURCE_DIR}/scripts/fuzz.sh ${CMAKE_BINARY_DIR}/fuzz 30)
set_tests_properties(cao_fuzz PROPERTIES LABELS fuzz TIMEOUT 90 SKIP_RETURN_CODE 77)
