# firmware/ports/linux: the controller application as a Linux process, vs-controller (docs/hil.md,
# docs/controller.md): SocketCAN bus, the simulated or a bus-only arm, lockstep or free-running
# time, its own configuration file. A composition root of firmware and HAL backends only — no
# host/, no sim/, no OpenCV — so that a Linux board's cross build (toolchains/aarch64-linux-gnu.cmake)
# builds it as the host build does.
add_library(vservo_linux_port STATIC
  src/controller_process.cpp
  src/controller_settings_file.cpp
  src/lockstep_bus.cpp)
add_library(vservo::linux_port ALIAS vservo_linux_port)
target_include_directories(vservo_linux_port PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vservo_linux_port PUBLIC vservo::app vservo::hal_linux vservo::hal_posix vservo::hal_simulated_arm)
vservo_warnings(vservo_linux_port)

add_executable(vs-controller tools/vs_controller.cpp)
target_link_libraries(vs-controller PRIVATE vservo::linux_port)
vservo_warnings(vs-controller)
# The configuration file with the defaults (docs/controller.md), for tests: VSERVO_SITL_YAML.
target_compile_definitions(vservo_linux_port INTERFACE VSERVO_SITL_YAML="${CMAKE_CURRENT_SOURCE_DIR}/sitl.yaml")
