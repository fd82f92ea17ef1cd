# firmware/ports/cortex_m/: bare-metal Cortex-M (ARMv7-M and ARMv6-M) on QEMU's MPS2 boards —
# startup and vector table, linker script, SysTick clock, semihosting console, CMSDK UART, SLCAN CAN
# backend — and the controller image. Configured only in an arm-none-eabi cross build (toolchains/).
set(VSERVO_CORTEX_M_DIR ${CMAKE_CURRENT_SOURCE_DIR} CACHE INTERNAL "")
set(VSERVO_CORTEX_M_LINKER_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/mps2.ld CACHE INTERNAL "")
include(${CMAKE_CURRENT_SOURCE_DIR}/heap_ban.cmake)

# The runtime every image links: startup (an object library, so that the vector table is linked
# whether or not anything references it), semihosting, the SysTick and APB timer clocks, the UART.
add_library(vservo_cortex_m OBJECT
  src/startup.cpp
  src/runtime.cpp
  src/semihosting.cpp
  src/systick_clock.cpp
  src/cmsdk_timer_clock.cpp
  src/cmsdk_uart.cpp)
add_library(vservo::cortex_m ALIAS vservo_cortex_m)
target_include_directories(vservo_cortex_m PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vservo_cortex_m PUBLIC vservo::hal)
vservo_firmware_warnings(vservo_cortex_m)

# vservo_add_image(NAME SOURCES src... [LIBS lib...] [HEAP_FREE] [LINKER_SCRIPT file]): a bare-metal
# executable NAME.elf on the MPS2 memory map (or LINKER_SCRIPT's), with its link map (NAME.elf.map)
# next to it; HEAP_FREE bans every allocation entry point (heap_ban.cmake).
function(vservo_add_image name)
  cmake_parse_arguments(arg "HEAP_FREE" "LINKER_SCRIPT" "SOURCES;LIBS" ${ARGN})
  if(NOT arg_LINKER_SCRIPT)
    set(arg_LINKER_SCRIPT ${VSERVO_CORTEX_M_LINKER_SCRIPT})
  endif()
  add_executable(${name} ${arg_SOURCES})
  set_target_properties(${name} PROPERTIES SUFFIX .elf LINK_DEPENDS ${arg_LINKER_SCRIPT})
  target_link_libraries(${name} PRIVATE vservo::cortex_m ${arg_LIBS})
  target_link_options(${name} PRIVATE -T${arg_LINKER_SCRIPT} "LINKER:-Map=$<TARGET_FILE:${name}>.map")
  if(arg_HEAP_FREE)
    vservo_ban_heap(${name})
  endif()
endfunction()

# The bus key of the image's installation page (.bus_key in .installation, mps2.ld), from a key
# file (32 hex digits, '#' comments): by default the tests' key, since the QEMU image is a test image.
set(VSERVO_IMAGE_KEY_FILE ${PROJECT_SOURCE_DIR}/tests/data/keys/test.key CACHE FILEPATH "Bus key programmed into the image")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${VSERVO_IMAGE_KEY_FILE})
file(STRINGS ${VSERVO_IMAGE_KEY_FILE} vservo_key_lines REGEX "^[ \t]*[0-9a-fA-F]")
string(REGEX REPLACE "[^0-9a-fA-F]" "" vservo_key_hex "${vservo_key_lines}")
string(LENGTH "${vservo_key_hex}" vservo_key_digits)
if(NOT vservo_key_digits EQUAL 32)
  message(FATAL_ERROR "${VSERVO_IMAGE_KEY_FILE}: expected 32 hex digits, found ${vservo_key_digits}")
endif()
string(REGEX REPLACE "([0-9a-fA-F][0-9a-fA-F])" "0x\\1, " VSERVO_IMAGE_KEY_BYTES "${vservo_key_hex}")
configure_file(src/bus_key.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/bus_key.cpp @ONLY)

# The control period of the image's installation page (beside the key; port/control_period.hpp).
set(VSERVO_IMAGE_PERIOD_MS 20 CACHE STRING "Control period programmed into the image, 1..1000 ms")
if(NOT VSERVO_IMAGE_PERIOD_MS MATCHES "^[0-9]+$" OR VSERVO_IMAGE_PERIOD_MS LESS 1 OR VSERVO_IMAGE_PERIOD_MS GREATER 1000)
  message(FATAL_ERROR "VSERVO_IMAGE_PERIOD_MS: expected 1..1000 (ms), got '${VSERVO_IMAGE_PERIOD_MS}'")
endif()
configure_file(src/control_period.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/control_period.cpp @ONLY)

# The controller image.
vservo_add_image(vservo_controller SOURCES src/controller_image.cpp ${CMAKE_CURRENT_BINARY_DIR}/bus_key.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/control_period.cpp LIBS vservo::app HEAP_FREE)
vservo_firmware_warnings(vservo_controller)

# The lockstep test image: steps once per tracker image on a simulated clock, for the closed loop
# over a Linux CAN stack under emulation (docs/hil.md, "The Cortex-M image in the loop").
vservo_add_image(vservo_controller_lockstep SOURCES src/lockstep_controller_image.cpp ${CMAKE_CURRENT_BINARY_DIR}/bus_key.cpp
  LIBS vservo::app HEAP_FREE)
vservo_firmware_warnings(vservo_controller_lockstep)
