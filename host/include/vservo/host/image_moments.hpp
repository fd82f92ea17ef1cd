// From camera data to a moment set: a grayscale image (binarised, dense moments) or tracked pixel
// points (discrete moments), both in normalised coordinates of the given camera, with lens
// distortion removed first when the camera has any.
#pragma once

#include <vector>

#include <opencv2/core.hpp>

#include "vservo/common/moment_set.hpp"
#include "vservo/host/camera_intrinsics.hpp"
#include "vservo/host/dense_moments.hpp"

namespace vservo {

// Undistorts the image when the camera has distortion (bilinear remap onto the same pinhole),
// then computes its dense moments. Throws std::invalid_argument on a wrong image size or type.
// Builds the engine's tables on every call: for one image at a time (tools); a tracker loop keeps
// a DenseMomentEngine.
MomentSet<double> image_dense_moments(const cv::Mat& gray, const CameraIntrinsics& camera,
                                      const Binarization& binarization);

// Discrete moments of pixel points, undistorted through cv::undistortPoints when needed.
MomentSet<double> pixel_point_moments(const std::vector<cv::Point2d>& pixels, const CameraIntrinsics& camera);

}  // namespace vservo
