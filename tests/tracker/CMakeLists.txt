# Unit tests of host/tracker/. The sample models in tests/data/models are also the fuzzer's seeds.
vservo_add_test(cao_model_test cao_model_test.cpp LABEL unit LIBS vservo::tracker)
target_compile_definitions(cao_model_test PRIVATE VSERVO_MODEL_DIR="${PROJECT_SOURCE_DIR}/tests/data/models")
vservo_add_test(point_line_feature_test point_line_feature_test.cpp LABEL unit LIBS vservo::tracker)
vservo_add_test(cylinder_limbs_test cylinder_limbs_test.cpp LABEL unit LIBS vservo::tracker)
vservo_add_test(circle_ellipse_feature_test circle_ellipse_feature_test.cpp LABEL unit LIBS vservo::tracker)
vservo_add_test(edge_consistency_test edge_consistency_test.cpp LABEL unit LIBS vservo::tracker)
vservo_add_test(edge_tracker_test edge_tracker_test.cpp LABEL unit LIBS vservo::tracker)
vservo_add_test(robust_weights_test robust_weights_test.cpp LABEL unit LIBS vservo::tracker)
vservo_add_test(ambiguous_site_test ambiguous_site_test.cpp LABEL unit LIBS vservo::tracker)
vservo_add_test(face_image_width_test face_image_width_test.cpp LABEL unit LIBS vservo::tracker)
vservo_add_test(moving_edges_test moving_edges_test.cpp LABEL unit LIBS vservo::tracker)
vservo_add_test(visible_edges_test visible_edges_test.cpp LABEL unit LIBS vservo::tracker)
vservo_add_test(tracker_parameters_test tracker_parameters_test.cpp LABEL unit LIBS vservo::tracker)
target_compile_definitions(tracker_parameters_test PRIVATE VSERVO_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}")
vservo_add_test(pose_estimator_test pose_estimator_test.cpp LABEL unit LIBS vservo::tracker)
vservo_add_test(pose_file_test pose_file_test.cpp LABEL unit LIBS vservo::tracker)
vservo_add_test(correspondence_file_test correspondence_file_test.cpp LABEL unit LIBS vservo::tracker)
vservo_add_test(pose_from_points_test pose_from_points_test.cpp LABEL unit LIBS vservo::tracker)

# vs-track as a user runs it, on a rendered box sequence written by a test helper.
add_executable(write_box_sequence write_box_sequence.cpp)
target_link_libraries(write_box_sequence PRIVATE vservo::tracker vservo_test_support opencv_imgcodecs)
vservo_warnings(write_box_sequence)
add_test(NAME vs_track_cli COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/vs_track_cli_test.py ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(vs_track_cli PROPERTIES LABELS tools)

# Accuracy on the synthetic sequences of sim/scene (fixture tracker_sequences, label tracker).
# Every sequence is held to the issue's bounds: median ≤ 2 mm and ≤ 0.5° (met with margin:
# 0.09–0.21 mm, 0.05–0.08°), worst frame ≤ 5 mm and ≤ 1.5°, no frame lost. Measured worst
# (docs/tracker.md): box 0.84 mm, 1.05°; box_cylinder 0.84 mm, 0.49°; nonconvex 1.24 mm, 0.83°.
# Each depends on a mechanism that the test fails without: the box on the edge-level test
# (edge_consistency; 14.7° without it), the nonconvex block on not tracking sites whose mask reaches
# a self-hidden edge (ambiguous_site; 2.95° at frame 63 without it) and on hiding faces thinner than
# a pixel (face_image_width; 2.22° at frame 113 without it, as its inner wall turns edge-on).
foreach(case "box;5;1.5;0" "box_cylinder;5;1.5;0" "nonconvex;5;1.5;0")
  list(GET case 0 object)
  list(GET case 1 worst_mm)
  list(GET case 2 worst_deg)
  list(GET case 3 max_lost)
  add_test(NAME tracker_sequence_${object}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/sequence_accuracy_test.py ${CMAKE_BINARY_DIR}/bin
            ${CMAKE_BINARY_DIR}/sequences/${object} ${CMAKE_CURRENT_SOURCE_DIR}/sequence_params.yaml ${worst_mm} ${worst_deg} ${max_lost})
  set_tests_properties(tracker_sequence_${object} PROPERTIES LABELS tracker FIXTURES_REQUIRED tracker_sequences)
endforeach()

# The hybrid tracker: its point feature, the face points, and the hybrid against edge-only.
vservo_add_test(point_reprojection_test point_reprojection_test.cpp LABEL unit LIBS vservo::tracker)
vservo_add_test(face_points_test face_points_test.cpp LABEL unit LIBS vservo::tracker vservo::sim_scene)
vservo_add_test(hybrid_tracking_test hybrid_tracking_test.cpp LABEL tracker LIBS vservo::tracker vservo::sim_scene)
# The hybrid at least as accurate as edge-only on the three accuracy sequences (measured: the same
# result, docs/tracker.md); 0.02 mm and 0.02° of slack for rounding.
foreach(object box box_cylinder nonconvex)
  add_test(NAME tracker_sequence_${object}_hybrid
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/hybrid_sequence_accuracy_test.py ${CMAKE_BINARY_DIR}/bin
            ${CMAKE_BINARY_DIR}/sequences/${object} ${CMAKE_CURRENT_SOURCE_DIR}/sequence_params.yaml 0.02 0.02)
  set_tests_properties(tracker_sequence_${object}_hybrid PROPERTIES LABELS tracker FIXTURES_REQUIRED tracker_sequences)
endforeach()
