// Binary rendering of a polygon given in pixel coordinates: a pixel is foreground when its centre
// (u, v) lies inside (even–odd rule, half-open on edges so that shared edges and vertices are
// counted once). The exact reference for what an ideal binarised camera image of a shape is.
#pragma once

#include <vector>

#include <opencv2/core.hpp>

namespace vservo::sim {

// Fills `image` (CV_8UC1) with `foreground` inside the polygon, leaving other pixels untouched.
void rasterize_polygon(cv::Mat& image, const std::vector<cv::Point2d>& polygon, unsigned char foreground);

}  // namespace vservo::sim
