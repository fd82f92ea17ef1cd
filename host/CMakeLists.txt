# host/: the tracker side (OpenCV allowed): image moments, camera models, tools.
add_library(vservo_host STATIC
  src/camera_intrinsics.cpp
  src/camera_section.cpp
  src/fast_point_moments.cpp
  src/image_moments.cpp
  src/json_writer.cpp
  src/moment_overlay.cpp
  src/point_file.cpp
  src/dense_moments.cpp
  src/field_reader.cpp
  src/file_next_to.cpp
  src/yaml_file_check.cpp
  src/opencv_log.cpp
  src/graded_moments.cpp)
add_library(vservo::host ALIAS vservo_host)
target_include_directories(vservo_host PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vservo_host PUBLIC vservo::core vservo::link opencv_core opencv_imgproc opencv_imgcodecs opencv_calib3d)
vservo_warnings(vservo_host)

# The DBC file, bus-load table and example candump log of the protocol (vs-dbc).
add_library(vservo_dbc STATIC src/dbc_writer.cpp)
add_library(vservo::dbc ALIAS vservo_dbc)
target_include_directories(vservo_dbc PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vservo_dbc PUBLIC vservo::common vservo::hal_linux)
vservo_warnings(vservo_dbc)

add_subdirectory(plot)
add_subdirectory(tracker)
add_subdirectory(points)
add_subdirectory(source)
add_subdirectory(measurement)
add_subdirectory(runner)
add_subdirectory(tools)
