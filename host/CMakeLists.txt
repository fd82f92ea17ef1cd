# host/: the tracker side (OpenCV allowed): image moments, camera models, tools.
add_library(vservo_host STATIC
  src/camera_intrinsics.cpp
  src/fast_point_moments.cpp
  src/image_moments.cpp
  src/json_writer.cpp
  src/moment_overlay.cpp
  src/point_file.cpp
  src/dense_moments.cpp
  src/dbc_writer.cpp
  src/argument_reader.cpp
  src/tool_main.cpp
  src/graded_moments.cpp)
add_library(vservo::host ALIAS vservo_host)
target_include_directories(vservo_host PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vservo_host PUBLIC vservo::core vservo::link vservo::hal_linux opencv_core opencv_imgproc opencv_imgcodecs opencv_calib3d)
vservo_warnings(vservo_host)

add_subdirectory(plot)
add_subdirectory(tracker)
add_subdirectory(tools)
