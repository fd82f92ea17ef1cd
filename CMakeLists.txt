# vservo — visual servoing controller firmware plus host tracker (see docs/architecture.md).
cmake_minimum_required(VERSION 3.25)
project(vservo VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

# Host parts (OpenCV tracker, simulation, Catch2 tests, benchmarks) are built unless this is a
# cross build of the firmware image, which must not depend on anything of the host.
if(CMAKE_CROSSCOMPILING)
  set(vservo_host_default OFF)
else()
  set(vservo_host_default ON)
endif()
option(VSERVO_BUILD_HOST "Build host tools, simulation, tests and benchmarks" ${vservo_host_default})
# A bare-metal Arm build (toolchains/cortex-m*.cmake) builds the Cortex-M port, its images and the
# target tests, which run in QEMU.
if(CMAKE_SYSTEM_NAME STREQUAL "Generic" AND CMAKE_SYSTEM_PROCESSOR STREQUAL "arm")
  set(VSERVO_CORTEX_M ON)
else()
  set(VSERVO_CORTEX_M OFF)
endif()
option(VSERVO_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

# The compiler cache (ccache, which scripts/setup.sh installs): the CI builds a clean clone every
# time, and most of what it compiles is what the previous run compiled. Optional: without ccache,
# or with -DVSERVO_CCACHE=OFF, or with no writable cache directory, the compilers run directly. The
# cache lives outside the checkout: in /var/cache/vservo/ccache (scripts/setup.sh creates it) when
# this user can write it and CCACHE_DIR names no other, else in ccache's own default directory.
# CCACHE_BASEDIR makes the paths under the source tree relative in what ccache hashes, so a clone
# at another path hits the same entries; the prefix map does the same for the build directory that
# -g writes into the objects (and that ccache then hashes), so a hit's debug info names paths
# relative to the source tree, never another clone's.
# A TU whose command line holds an absolute path of the tree (the VSERVO_*_DIR test definitions)
# misses, as it must: its object embeds that path. Depend mode: ccache takes the headers from the
# compiler's own -MD list instead of running the preprocessor once more on a miss, which makes a
# cold build no slower than without ccache. The aarch64 cross build goes through it too. In a
# Cortex-M build only the target tests do (VSERVO_TARGET_TEST_LAUNCHER, tests/target): ccache 4.7
# does not store the .ci call graphs of -fcallgraph-info, and a hit would leave none for the stack
# check, which reads those of the images' objects (firmware/), never the tests'.
option(VSERVO_CCACHE "Compile through ccache when it is installed" ON)
find_program(VSERVO_CCACHE_PROGRAM ccache)
set(VSERVO_TARGET_TEST_LAUNCHER "")
if(VSERVO_CCACHE AND VSERVO_CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(vservo_ccache_env CCACHE_BASEDIR=${PROJECT_SOURCE_DIR} CCACHE_DEPEND=1)
  # ccache fails the compile when it cannot write its cache: a directory it cannot write is none.
  function(vservo_writable_dir dir out)
    execute_process(COMMAND sh -c "mkdir -p \"$1\" && test -w \"$1\"" sh "${dir}"
      RESULT_VARIABLE unwritable OUTPUT_QUIET ERROR_QUIET)
    if(unwritable)
      set(${out} OFF PARENT_SCOPE)
    else()
      set(${out} ON PARENT_SCOPE)
    endif()
  endfunction()
  set(vservo_ccache_dir /var/cache/vservo/ccache)
  set(vservo_ccache_writable OFF)
  if(NOT DEFINED ENV{CCACHE_DIR} AND IS_DIRECTORY ${vservo_ccache_dir})
    vservo_writable_dir(${vservo_ccache_dir} vservo_ccache_writable)
  endif()
  if(vservo_ccache_writable)
    list(APPEND vservo_ccache_env CCACHE_DIR=${vservo_ccache_dir})
  else()
    execute_process(COMMAND ${VSERVO_CCACHE_PROGRAM} --get-config cache_dir
      OUTPUT_VARIABLE vservo_ccache_dir OUTPUT_STRIP_TRAILING_WHITESPACE)
    vservo_writable_dir("${vservo_ccache_dir}" vservo_ccache_writable)
  endif()
  if(NOT vservo_ccache_writable)
    message(STATUS "ccache: cannot write ${vservo_ccache_dir}, compiling without it")
  else()
    set(vservo_launcher ${CMAKE_COMMAND} -E env ${vservo_ccache_env} ${VSERVO_CCACHE_PROGRAM})
    if(VSERVO_CORTEX_M)
      set(VSERVO_TARGET_TEST_LAUNCHER ${vservo_launcher})
    else()
      set(CMAKE_C_COMPILER_LAUNCHER ${vservo_launcher})
      set(CMAKE_CXX_COMPILER_LAUNCHER ${vservo_launcher})
      add_compile_options(-fdebug-prefix-map=${PROJECT_SOURCE_DIR}=.)
    endif()
  endif()
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

# Strict warnings, as errors, on every project target. Firmware-side code (common/, firmware/)
# also refuses silent float→double promotion, which costs a software call on a single-precision FPU.
function(vservo_warnings target)
  target_compile_options(${target} PRIVATE
    -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion -Wold-style-cast
    -Wnon-virtual-dtor -Woverloaded-virtual -Wnull-dereference -Wcast-align -Werror)
endfunction()
function(vservo_firmware_warnings target)
  vservo_warnings(${target})
  target_compile_options(${target} PRIVATE -Wdouble-promotion -fno-exceptions -fno-rtti)
endfunction()

if(VSERVO_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

if(VSERVO_CORTEX_M)
  include(firmware/ports/cortex_m/target_settings.cmake)
endif()

add_subdirectory(common)
add_subdirectory(firmware)
add_subdirectory(hal)
add_subdirectory(host/link)

if(VSERVO_BUILD_HOST)
  find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d)
  add_subdirectory(host)
  add_subdirectory(sim)
  add_subdirectory(firmware/ports/linux)
  add_subdirectory(host/process)
  enable_testing()
  add_subdirectory(tests)
elseif(VSERVO_CORTEX_M)
  add_subdirectory(firmware/ports/cortex_m)
  enable_testing()
  add_subdirectory(tests/target)
elseif(CMAKE_SYSTEM_NAME STREQUAL "Linux")
  # A Linux board (toolchains/aarch64-linux-gnu.cmake): the firmware's Linux port, vs-controller,
  # which needs nothing of the host.
  add_subdirectory(firmware/ports/linux)
endif()
