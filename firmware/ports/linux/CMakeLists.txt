# firmware/ports/linux: the controller application as a Linux process (issue 5, docs/hil.md):
# SocketCAN bus, the simulated arm, lockstep or free-running time. Its composition root links
# sim/ (the arm) — the SITL shape of ArduPilot; firmware/core and firmware/app still never do.
add_library(vservo_linux_port STATIC
  src/controller_process.cpp
  src/lockstep_bus.cpp)
add_library(vservo::linux_port ALIAS vservo_linux_port)
target_include_directories(vservo_linux_port PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vservo_linux_port PUBLIC vservo::app vservo::hal_linux vservo::sil)
vservo_warnings(vservo_linux_port)

add_executable(vs-controller tools/vs_controller.cpp)
target_link_libraries(vs-controller PRIVATE vservo::linux_port vservo::host)
vservo_warnings(vs-controller)
