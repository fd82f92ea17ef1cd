# host/tracker/: the model-based edge tracker (paper §3) and what it starts from: .cao models, pose
# files, the initial pose from 2D–3D correspondences. One source a line, so parallel additions merge.
add_library(vservo_tracker STATIC
  src/cao_model.cpp
  src/correspondence_file.cpp
  src/pose_file.cpp
  src/pose_from_points.cpp
  src/text_fields.cpp
)
add_library(vservo::tracker ALIAS vservo_tracker)
target_include_directories(vservo_tracker PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vservo_tracker PUBLIC vservo::common vservo::host Eigen3::Eigen opencv_core opencv_calib3d)
vservo_warnings(vservo_tracker)
