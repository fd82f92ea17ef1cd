# sim/: what the simulated world needs — planar objects, 3D scenes, rendering, the closed loop.
add_library(vservo_sim STATIC
  src/polygon_rasterizer.cpp)
add_library(vservo::sim ALIAS vservo_sim)
target_include_directories(vservo_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vservo_sim PUBLIC vservo::common Eigen3::Eigen opencv_core)
vservo_warnings(vservo_sim)

add_executable(vs-make-sample tools/vs_make_sample.cpp)
target_link_libraries(vs-make-sample PRIVATE vservo::sim vservo::host opencv_imgcodecs)
vservo_warnings(vs-make-sample)
add_subdirectory(scene)
add_subdirectory(planar)

# The closed loop (docs/scenarios.md): scenarios, the simulated camera, vs-sim.
add_subdirectory(sil)
add_executable(vs-sim tools/vs_sim.cpp)
target_link_libraries(vs-sim PRIVATE vservo::sil vservo::process vservo::hal_posix)
vservo_warnings(vs-sim)
add_executable(vs-basin tools/vs_basin.cpp)
target_link_libraries(vs-basin PRIVATE vservo::sil vservo::hal_posix)
vservo_warnings(vs-basin)

# An arm on the bus (docs/hil.md, "An arm on the bus"): the simulated arm as a node of its own,
# moved by the controller's authenticated CameraVelocity.
add_library(vservo_arm_node STATIC arm_node/src/arm_node.cpp)
add_library(vservo::arm_node ALIAS vservo_arm_node)
target_include_directories(vservo_arm_node PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/arm_node/include)
target_link_libraries(vservo_arm_node PUBLIC vservo::hal_simulated_arm vservo::hal vservo::common)
vservo_warnings(vservo_arm_node)
if(TARGET vservo::hal_linux)
  add_executable(vs-arm tools/vs_arm.cpp)
  target_link_libraries(vs-arm PRIVATE vservo::arm_node vservo::hal_linux)
  vservo_warnings(vs-arm)
endif()
