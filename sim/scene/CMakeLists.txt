# sim/scene/: textured 3D models rendered exactly over clutter, with occluders, lighting changes and
# noise — the synthetic sequences of the model-based edge tracker, and the simulated camera of a 3D
# object as an image source.
add_library(vservo_sim_scene STATIC
  src/cao_writer.cpp
  src/clutter_background.cpp
  src/lighting.cpp
  src/model_appearance.cpp
  src/model_renderer.cpp
  src/object_catalogue.cpp
  src/object_model.cpp
  src/occluder.cpp
  src/pixel_coverage.cpp
  src/pixel_sample_pattern.cpp
  src/ray_surfaces.cpp
  src/scene_camera.cpp
  src/sequence_generator.cpp
  src/texture.cpp
  src/trajectory.cpp)
add_library(vservo::sim_scene ALIAS vservo_sim_scene)
target_include_directories(vservo_sim_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vservo_sim_scene PUBLIC vservo::common vservo::source Eigen3::Eigen opencv_core PRIVATE opencv_imgproc)
vservo_warnings(vservo_sim_scene)
# Rendering is millions of small fixed-size Eigen operations per frame, which at -O0 run ~30x slower
# than inlined: a Debug (ASan + UBSan) build still optimises this library lightly, so the sequence
# fixture stays within minutes while every check of the sanitizers remains.
target_compile_options(vservo_sim_scene PRIVATE $<$<CONFIG:Debug>:-O1>)

add_executable(vs-make-sequence tools/vs_make_sequence.cpp)
target_link_libraries(vs-make-sequence PRIVATE vservo::sim_scene vservo::host opencv_imgcodecs)
vservo_warnings(vs-make-sequence)
