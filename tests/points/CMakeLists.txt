# Tests of host/points/ (the point tracker of paper §2.3) on images of sim/planar's textured plate.
vservo_add_test(corner_detection_test corner_detection_test.cpp LABEL unit LIBS vservo::points vservo::sim_planar)
vservo_add_test(frame_tracking_test frame_tracking_test.cpp LABEL unit LIBS vservo::points vservo::sim_planar opencv_imgproc)
vservo_add_test(point_set_tracker_test point_set_tracker_test.cpp LABEL unit LIBS vservo::points vservo::sim_planar)
