# firmware/app/: the control loop. Talks only to the HAL interfaces; the same code runs in the
# linux port, the simulation and the microcontroller image.
add_library(vservo_app STATIC src/controller_instantiations.cpp)
add_library(vservo::app ALIAS vservo_app)
target_include_directories(vservo_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vservo_app PUBLIC vservo::core vservo::hal vservo::crypto)
vservo_firmware_warnings(vservo_app)
