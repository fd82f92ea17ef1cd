// A picture of what the moments say: the centre of gravity, the equivalent ellipse (the ellipse
// with the same area-normalised second moments: semi-axes 2 sqrt(λ/m00) of the centred
// second-moment matrix, for dense regions) and the oriented principal axis α, drawn over the
// image — current in green, desired in blue, as the paper draws them (its Fig. 1 and 4).
#pragma once

#include <vector>

#include <opencv2/core.hpp>

#include "vservo/common/moment_set.hpp"
#include "vservo/host/camera_intrinsics.hpp"

namespace vservo {

struct MomentDrawing {
  MomentSet<double> moments;
  double alpha = 0.0;               // the feature α, oriented or mod π
  std::vector<cv::Point2d> points;  // drawn as dots when given (discrete moments)
};

// `background` is CV_8UC1 (or empty: a black canvas of the camera's size). The result is CV_8UC3.
cv::Mat draw_moment_overlay(const cv::Mat& background, const CameraIntrinsics& camera, const MomentDrawing& current,
                            const MomentDrawing* desired = nullptr);

}  // namespace vservo
