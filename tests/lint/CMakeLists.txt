# Static analysis (label lint): the whole tree at zero findings, a probe showing that a known
# finding does fail it, and a scratch tree showing that the result cache never hides a change. Both need the build's compile_commands.json (CMAKE_EXPORT_COMPILE_COMMANDS).
find_program(VSERVO_CLANG_TIDY NAMES clang-tidy-14 clang-tidy)
find_program(VSERVO_CPPCHECK NAMES cppcheck)
if(NOT VSERVO_CLANG_TIDY OR NOT VSERVO_CPPCHECK)
  # Not a silent skip: the tests exist and say why they cannot run (scripts/setup.sh installs both).
  set(lint_missing "clang-tidy or cppcheck not found (scripts/setup.sh installs them)")
  foreach(name static_analysis lint_probe lint_cache)
    add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} -E echo "SKIPPED: ${lint_missing}")
    set_tests_properties(${name} PROPERTIES LABELS lint SKIP_REGULAR_EXPRESSION "SKIPPED")
  endforeach()
  return()
endif()

add_test(NAME static_analysis
  COMMAND ${PROJECT_SOURCE_DIR}/scripts/static-analysis.sh --build ${CMAKE_BINARY_DIR})
add_test(NAME lint_probe
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lint_probe_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
add_test(NAME lint_cache
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lint_cache_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(static_analysis lint_probe lint_cache PROPERTIES LABELS lint
  ENVIRONMENT "CLANG_TIDY=${VSERVO_CLANG_TIDY};CPPCHECK=${VSERVO_CPPCHECK}")
# clang-tidy over the Eigen- and OpenCV-heavy sources takes minutes on two cores.
set_tests_properties(static_analysis PROPERTIES TIMEOUT 2400 PROCESSORS 2)

# The dependency rule and one namespace per include folder (docs/architecture.md): the tree holds
# them, and the checker reports each rule broken on purpose in a scratch tree.
add_test(NAME architecture_rules COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/architecture_check.py
  ${PROJECT_SOURCE_DIR} --build ${CMAKE_BINARY_DIR})
add_test(NAME architecture_rules_self_test COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/architecture_check.py --self-test)
set_tests_properties(architecture_rules architecture_rules_self_test PROPERTIES LABELS "lint;unit")
