# hal/: the interfaces the firmware talks to (CanBus, Arm, Clock) and their backends, one folder
# each. The interfaces and the loopback bus are firmware-safe (no heap, no exceptions); the Linux
# backends (SocketCAN, POSIX clock, candump logs) are for the linux port and the host. SLCAN (a
# CAN bus over a serial line) is firmware-safe too: the Cortex-M image's bus; so is the bus-only
# arm (bus_only/), the Cortex-M image's arm and vs-controller's "arm: bus_only".
add_library(vservo_hal INTERFACE)
add_library(vservo::hal ALIAS vservo_hal)
target_include_directories(vservo_hal INTERFACE
  ${CMAKE_CURRENT_SOURCE_DIR}/include
  ${CMAKE_CURRENT_SOURCE_DIR}/bus_only/include
  ${CMAKE_CURRENT_SOURCE_DIR}/loopback/include
  ${CMAKE_CURRENT_SOURCE_DIR}/simulated/include
  ${CMAKE_CURRENT_SOURCE_DIR}/slcan/include)
target_link_libraries(vservo_hal INTERFACE vservo::common vservo::crypto)

if(CMAKE_SYSTEM_NAME STREQUAL "Linux")
  # The POSIX process: stop signals, the monotonic clock, the command line, the tools' exit status
  # and the YAML-subset configuration files; no CAN (the host's image tools use it too).
  add_library(vservo_hal_posix STATIC
    posix/src/argument_reader.cpp
    posix/src/stop_signal.cpp
    posix/src/system_random_source.cpp
    posix/src/key_file.cpp
    posix/src/tool_main.cpp
    posix/src/yaml_document.cpp
    posix/src/yaml_field_reader.cpp
    posix/src/yaml_node.cpp)
  add_library(vservo::hal_posix ALIAS vservo_hal_posix)
  target_include_directories(vservo_hal_posix PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/posix/include)
  target_link_libraries(vservo_hal_posix PUBLIC vservo::hal vservo::crypto)
  vservo_warnings(vservo_hal_posix)

  # The Linux CAN backends: SocketCAN, candump logs and their replay.
  add_library(vservo_hal_linux STATIC
    socketcan/src/socketcan_bus.cpp
    candump/src/candump_log.cpp
    candump/src/replay_bus.cpp)
  add_library(vservo::hal_linux ALIAS vservo_hal_linux)
  target_include_directories(vservo_hal_linux PUBLIC
    ${CMAKE_CURRENT_SOURCE_DIR}/socketcan/include
    ${CMAKE_CURRENT_SOURCE_DIR}/candump/include)
  target_link_libraries(vservo_hal_linux PUBLIC vservo::hal_posix)
  vservo_warnings(vservo_hal_linux)

  add_library(vservo_hal_header_only_backends OBJECT src/header_only_backends.cpp)
  target_link_libraries(vservo_hal_header_only_backends PRIVATE vservo::hal_linux)
  vservo_warnings(vservo_hal_header_only_backends)
endif()

# The simulated arm, SITL's Arm backend (vs-controller, the one-process SIL loop), on every Linux
# build: the aarch64 cross build's vs-controller links it too.
if(CMAKE_SYSTEM_NAME STREQUAL "Linux")
  add_subdirectory(simulated_arm)
endif()
