# tests/: one Catch2 executable per test file, each test case registered with CTest under its name
# and labelled (unit: fast, in-process; later labels: sil, hil, target).
find_package(Catch2 2.13 REQUIRED)
find_package(Python3 REQUIRED COMPONENTS Interpreter)
include(Catch)

add_library(vservo_catch_main OBJECT support/catch_main.cpp)
target_link_libraries(vservo_catch_main PUBLIC Catch2::Catch2)

add_library(vservo_test_support INTERFACE)
target_include_directories(vservo_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support
  ${PROJECT_SOURCE_DIR}/sim/include)
target_link_libraries(vservo_test_support INTERFACE vservo::core vservo::app Catch2::Catch2)

# The sanitizer build registers neither the cases tagged [release_only] (closed loops whose every
# code path another case of the same file runs: under the sanitizers they find nothing more, at
# half a minute to a minute and a half each) nor the benchmarks' and the
# distributions' executables, whose labels (bench, basin) its test stage leaves out.
if(VSERVO_SANITIZE)
  set(vservo_test_spec TEST_SPEC "~[release_only]")
else()
  set(vservo_test_spec)
endif()

# vservo_add_test(NAME source.cpp LABEL label [LIBS lib...])
function(vservo_add_test name source)
  cmake_parse_arguments(arg "" "LABEL" "LIBS" ${ARGN})
  add_executable(${name} ${source} $<TARGET_OBJECTS:vservo_catch_main>)
  target_link_libraries(${name} PRIVATE vservo_test_support Catch2::Catch2 ${arg_LIBS})
  vservo_warnings(${name})
  catch_discover_tests(${name} TEST_PREFIX "${name}:" ${vservo_test_spec} PROPERTIES LABELS ${arg_LABEL})
endfunction()

add_subdirectory(unit)
add_subdirectory(hal)
add_subdirectory(app)
add_subdirectory(tracker)
add_subdirectory(points)
add_subdirectory(fuzz)
if(NOT VSERVO_SANITIZE)
  add_subdirectory(bench)
endif()
add_subdirectory(scene)
add_subdirectory(plot)
add_subdirectory(sim/planar)
add_subdirectory(sil)
add_subdirectory(runner)
add_subdirectory(lint)
add_subdirectory(ports)
add_subdirectory(arm_node)
add_subdirectory(hil)

# The tools as a user runs them.
add_test(NAME vs_moments_cli COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/vs_moments_cli_test.py ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(vs_moments_cli PROPERTIES LABELS tools)

# The DBC: checked in, equal to vs-dbc's output, and decoding the frames the encoder writes.
add_test(NAME dbc_check COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/dbc_check.py
  ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR}/docs/vservo.dbc)
set_tests_properties(dbc_check PROPERTIES LABELS tools)
