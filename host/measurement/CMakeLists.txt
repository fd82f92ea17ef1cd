# host/measurement: what the controller servoes on, from a frame — dense moments, discrete moments
# of points (given with the frame, or tracked in its image by host/points), the pose of a .cao
# model — behind one Measurement interface.
add_library(vservo_measurement STATIC
  src/binarization_settings.cpp
  src/dense_moment_measurement.cpp
  src/model_pose_measurement.cpp
  src/point_moment_measurement.cpp
  src/tracked_point_moment_measurement.cpp
  src/tracked_point_settings.cpp)
add_library(vservo::measurement ALIAS vservo_measurement)
target_include_directories(vservo_measurement PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vservo_measurement PUBLIC vservo::source vservo::host vservo::tracker vservo::points opencv_calib3d)
vservo_warnings(vservo_measurement)
