# Unit tests of common/ and firmware/core/ (no OpenCV) ...
vservo_add_test(moment_set_test moment_set_test.cpp LABEL unit)
vservo_add_test(polygon_moments_test polygon_moments_test.cpp LABEL unit)
vservo_add_test(point_moments_test point_moments_test.cpp LABEL unit)

# ... and of host/ (OpenCV).
