# sim/planar/: planar objects of any shape (polygons, bitmaps) seen by a simulated pinhole camera
# with distortion, rendered with exact area coverage — the images of the closed-loop moment servo
# (paper §2.2).
add_library(vservo_sim_planar STATIC
  src/coverage_accumulator.cpp
  src/object_outline.cpp
  src/planar_object.cpp
  src/planar_renderer.cpp
  src/planar_scene.cpp
  src/planar_texture.cpp
  src/sim_camera.cpp)
add_library(vservo::sim_planar ALIAS vservo_sim_planar)
target_include_directories(vservo_sim_planar PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vservo_sim_planar PUBLIC vservo::common Eigen3::Eigen opencv_core PRIVATE opencv_imgproc opencv_imgcodecs)
vservo_warnings(vservo_sim_planar)
# Hundreds of frames per closed-loop scenario also run under ASan in CI: keep the Debug build of
# this library lightly optimised (as sim/scene/), every sanitizer check stays.
target_compile_options(vservo_sim_planar PRIVATE $<$<CONFIG:Debug>:-O1>)
