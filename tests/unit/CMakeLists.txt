# Unit tests of common/ and firmware/core/ (no OpenCV) ...
vservo_add_test(moment_set_test moment_set_test.cpp LABEL unit)
vservo_add_test(polygon_moments_test polygon_moments_test.cpp LABEL unit)
vservo_add_test(point_moments_test point_moments_test.cpp LABEL unit)
vservo_add_test(bivariate_polynomial_test bivariate_polynomial_test.cpp LABEL unit)
vservo_add_test(warped_moments_test warped_moments_test.cpp LABEL unit)
vservo_add_test(moment_interaction_test moment_interaction_test.cpp LABEL unit)
vservo_add_test(feature_interaction_test feature_interaction_test.cpp LABEL unit)
vservo_add_test(invariant_test invariant_test.cpp LABEL unit)
vservo_add_test(orientation_test orientation_test.cpp LABEL unit)
vservo_add_test(desired_interaction_test desired_interaction_test.cpp LABEL unit)
vservo_add_test(jacobi_svd_test jacobi_svd_test.cpp LABEL unit)
vservo_add_test(control_law_test control_law_test.cpp LABEL unit)
vservo_add_test(error_rate_estimator_test error_rate_estimator_test.cpp LABEL unit)
vservo_add_test(se3_test se3_test.cpp LABEL unit)
vservo_add_test(plane_pose_from_moments_test plane_pose_from_moments_test.cpp LABEL unit)
# Its hundred global estimates (48 Levenberg–Marquardt starts on Jets each) take over 10 min at
# -O0 under the sanitizers, 5 min at -O1: the Debug build optimises this test lightly, as it does
# the simulated arm, sanitizers still on.
target_compile_options(plane_pose_from_moments_test PRIVATE $<$<CONFIG:Debug>:-O1>)
vservo_add_test(core_no_heap_test core_no_heap_test.cpp LABEL unit)
vservo_add_test(float_pipeline_test float_pipeline_test.cpp LABEL unit)
vservo_add_test(fixed_point_test fixed_point_test.cpp LABEL unit)
vservo_add_test(fixed_core_test fixed_core_test.cpp LABEL unit)
vservo_add_test(normalised_features_test normalised_features_test.cpp LABEL unit)

# ... and of host/ (OpenCV).
vservo_add_test(dense_moments_test dense_moments_test.cpp LABEL unit LIBS vservo::host)
vservo_add_test(graded_moments_test graded_moments_test.cpp LABEL unit LIBS vservo::host vservo::sim)
vservo_add_test(image_features_test image_features_test.cpp LABEL unit LIBS vservo::host vservo::sim)
vservo_add_test(camera_intrinsics_test camera_intrinsics_test.cpp LABEL unit LIBS vservo::host)
vservo_add_test(yaml_file_check_test yaml_file_check_test.cpp LABEL unit LIBS vservo::host)
target_compile_definitions(yaml_file_check_test PRIVATE VSERVO_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}"
  VSERVO_FUZZ_REGRESSION_DIR="${PROJECT_SOURCE_DIR}/tests/fuzz/regressions")
vservo_add_test(fast_point_moments_test fast_point_moments_test.cpp LABEL unit LIBS vservo::host)
vservo_add_test(image_moments_test image_moments_test.cpp LABEL unit LIBS vservo::host vservo::sim opencv_calib3d)

# The CAN protocol (common/include/vservo/protocol).
vservo_add_test(crc8_test crc8_test.cpp LABEL unit)
vservo_add_test(aes128_cmac_test aes128_cmac_test.cpp LABEL unit LIBS vservo::crypto)
vservo_add_test(message_catalogue_test message_catalogue_test.cpp LABEL unit)
vservo_add_test(frame_codec_test frame_codec_test.cpp LABEL unit)
vservo_add_test(sample_assembler_test sample_assembler_test.cpp LABEL unit)
vservo_add_test(moment_codec_test moment_codec_test.cpp LABEL unit LIBS vservo::core)
vservo_add_test(pose_servo_test pose_servo_test.cpp LABEL unit)
vservo_add_test(supervisor_test supervisor_test.cpp LABEL unit)
vservo_add_test(pose_codec_test pose_codec_test.cpp LABEL unit)
vservo_add_test(controller_link_test controller_link_test.cpp LABEL unit LIBS vservo::link)
vservo_add_test(argument_reader_test argument_reader_test.cpp LABEL unit LIBS vservo::hal_posix)
