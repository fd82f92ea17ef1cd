# hal/: the interfaces the firmware talks to (CanBus, Arm, Clock) and their backends, one folder
# each. The interfaces and the loopback bus are firmware-safe (no heap, no exceptions); the Linux
# backends (SocketCAN, POSIX clock, candump logs) are for the linux port and the host. SLCAN (a
# CAN bus over a serial line) is firmware-safe too: the Cortex-M image's bus.
add_library(vservo_hal INTERFACE)
add_library(vservo::hal ALIAS vservo_hal)
target_include_directories(vservo_hal INTERFACE
  ${CMAKE_CURRENT_SOURCE_DIR}/include
  ${CMAKE_CURRENT_SOURCE_DIR}/loopback/include
  ${CMAKE_CURRENT_SOURCE_DIR}/simulated/include
  ${CMAKE_CURRENT_SOURCE_DIR}/slcan/include)
target_link_libraries(vservo_hal INTERFACE vservo::common)

if(CMAKE_SYSTEM_NAME STREQUAL "Linux")
  add_library(vservo_hal_linux STATIC
    socketcan/src/socketcan_bus.cpp
    candump/src/candump_log.cpp
    candump/src/replay_bus.cpp
    posix/src/stop_signal.cpp)
  add_library(vservo::hal_linux ALIAS vservo_hal_linux)
  target_include_directories(vservo_hal_linux PUBLIC
    ${CMAKE_CURRENT_SOURCE_DIR}/socketcan/include
    ${CMAKE_CURRENT_SOURCE_DIR}/candump/include
    ${CMAKE_CURRENT_SOURCE_DIR}/posix/include)
  target_link_libraries(vservo_hal_linux PUBLIC vservo::hal)
  vservo_warnings(vservo_hal_linux)

  add_library(vservo_hal_header_only_backends OBJECT src/header_only_backends.cpp)
  target_link_libraries(vservo_hal_header_only_backends PRIVATE vservo::hal_linux)
  vservo_warnings(vservo_hal_header_only_backends)
endif()
