# host/link: the host's end of the CAN protocol (ControllerLink). Only the protocol and the HAL's
# CanBus, no OpenCV and no heap, so it builds everywhere — in the host tools, the simulation, and
# the cross builds whose target tests play the host (tests/target/step_bench.cpp).
add_library(vservo_link STATIC src/controller_link.cpp src/controller_link_random_nonce.cpp)
add_library(vservo::link ALIAS vservo_link)
target_include_directories(vservo_link PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vservo_link PUBLIC vservo::common vservo::hal)
vservo_firmware_warnings(vservo_link)
