// A picture of what the moments say: the centre of gravity, the equivalent ellipse (the ellipse
// with the same area-normalised second moments: semi-axes 2 sqrt(λ/m00) of the centred
// second-moment matrix, for dense regions) and the oriented principal axis α, drawn in green over
// the image — as the paper draws the current features (its Fig. 1 and 4).
#pragma once

#include <vector>

#include <opencv2/core.hpp>

#include "vservo/common/moment_set.hpp"
#include "vservo/host/camera_intrinsics.hpp"

namespace vservo {

// `background` is CV_8UC1 (or empty: a black canvas of the camera's size); `points` are drawn as
// dots when given (discrete moments). The result is CV_8UC3.
cv::Mat draw_moment_overlay(const cv::Mat& background, const CameraIntrinsics& camera, const MomentSet<double>& moments,
                            double alpha, const std::vector<cv::Point2d>& points = {});

}  // namespace vservo
