# Tests of the model-based edge tracker (host/tracker).
vservo_add_test(point_line_feature_test point_line_feature_test.cpp LABEL unit LIBS vservo::tracker)
vservo_add_test(edge_tracker_test edge_tracker_test.cpp LABEL unit LIBS vservo::tracker)
