# host/points/: image points of a planar object (paper §2.3): Harris and Shi–Tomasi corners, SSD
# block matching and pyramidal Lucas–Kanade from frame to frame, and the tracker of a fixed point
# set (ORB matching for the start, RANSAC homography, re-acquisition of lost points). One source a
# line, so parallel additions merge.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc calib3d features2d video)
add_library(vservo_points STATIC
  src/corner_detection.cpp
  src/corner_detection_parameters.cpp
  src/frame_tracking.cpp
  src/klt_tracking.cpp
  src/planar_matching.cpp
  src/point_set_frame.cpp
  src/point_set_tracker.cpp
  src/point_set_tracker_parameters.cpp
  src/predicted_view.cpp
  src/ssd_tracking.cpp
)
add_library(vservo::points ALIAS vservo_points)
target_include_directories(vservo_points PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vservo_points PUBLIC opencv_core opencv_features2d PRIVATE opencv_imgproc opencv_calib3d opencv_video)
vservo_warnings(vservo_points)
