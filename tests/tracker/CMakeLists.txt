# Unit tests of host/tracker/. The sample models in tests/data/models are also the fuzzer's seeds.
vservo_add_test(cao_model_test cao_model_test.cpp LABEL unit LIBS vservo::tracker)
target_compile_definitions(cao_model_test PRIVATE VSERVO_MODEL_DIR="${PROJECT_SOURCE_DIR}/tests/data/models")
vservo_add_test(point_line_feature_test point_line_feature_test.cpp LABEL unit LIBS vservo::tracker)
vservo_add_test(edge_tracker_test edge_tracker_test.cpp LABEL unit LIBS vservo::tracker)
vservo_add_test(robust_weights_test robust_weights_test.cpp LABEL unit LIBS vservo::tracker)
vservo_add_test(moving_edges_test moving_edges_test.cpp LABEL unit LIBS vservo::tracker)
