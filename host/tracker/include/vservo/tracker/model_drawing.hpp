// Drawing of the tracked model over an image: the visible, unhidden parts of the model edges at
// the tracker's pose, and optionally its Moving Edge sites (inliers and outliers).
#pragma once

#include <opencv2/core.hpp>

#include "vservo/tracker/edge_tracker.hpp"

namespace vservo::tracker {

// image: 8-bit BGR of the camera's size, drawn in place.
void draw_model(cv::Mat& image, const EdgeTracker& tracker, const cv::Scalar& colour, bool with_sites);

}  // namespace vservo::tracker
