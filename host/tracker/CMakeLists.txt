# host/tracker/: the model-based edge tracker (paper §3) and what it starts from: .cao models, pose
# files, the initial pose from 2D–3D correspondences. One source a line, so parallel additions merge.
add_library(vservo_tracker STATIC
  src/ambiguous_site.cpp
  src/cao_model.cpp
  src/circle_ellipse_feature.cpp
  src/cylinder_limbs.cpp
  src/edge_consistency.cpp
  src/edge_tracker.cpp
  src/face_points.cpp
  src/face_image_width.cpp
  src/model_drawing.cpp
  src/model_edges.cpp
  src/moving_edge_masks.cpp
  src/moving_edges.cpp
  src/point_line_feature.cpp
  src/point_reprojection.cpp
  src/pose_estimator.cpp
  src/robust_weights.cpp
  src/tracker_parameters.cpp
  src/visible_edges.cpp
  src/correspondence_file.cpp
  src/pose_file.cpp
  src/pose_from_points.cpp
  src/text_fields.cpp
)
add_library(vservo::tracker ALIAS vservo_tracker)
target_include_directories(vservo_tracker PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vservo_tracker PUBLIC vservo::common vservo::host vservo::points Eigen3::Eigen opencv_core opencv_imgproc opencv_calib3d)
vservo_warnings(vservo_tracker)

add_executable(vs-track tools/vs_track.cpp)
target_link_libraries(vs-track PRIVATE vservo::tracker vservo::source vservo::hal_posix opencv_imgcodecs opencv_highgui opencv_videoio)
vservo_warnings(vs-track)
