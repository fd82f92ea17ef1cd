add_library(vservo_core STATIC
  src/core_instantiations.cpp)
add_library(vservo::core ALIAS vservo_core)
target_include_directories(vservo_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vservo_core PUBLIC vservo::common)
vservo_firmware_warnings(vservo_core)
