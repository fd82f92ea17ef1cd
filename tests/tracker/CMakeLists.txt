# Unit tests of host/tracker/. The sample models in tests/data/models are also the fuzzer's seeds.
vservo_add_test(cao_model_test cao_model_test.cpp LABEL unit LIBS vservo::tracker)
target_compile_definitions(cao_model_test PRIVATE VSERVO_MODEL_DIR="${PROJECT_SOURCE_DIR}/tests/data/models")
vservo_add_test(pose_file_test pose_file_test.cpp LABEL unit LIBS vservo::tracker)
vservo_add_test(correspondence_file_test correspondence_file_test.cpp LABEL unit LIBS vservo::tracker)
vservo_add_test(pose_from_points_test pose_from_points_test.cpp LABEL unit LIBS vservo::tracker)
