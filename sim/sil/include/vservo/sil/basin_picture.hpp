// The picture of a basin benchmark: each start a marker at its two parameters (tilt × roll, or a
// calibration error's principal-point shift), green for a success, red for a failure with one
// marker shape per cause, the causes in the legend.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

namespace vservo::sil {

struct BasinPoint {
  double x = 0.0;
  double y = 0.0;
  std::string cause;  // "none": a success
};

struct BasinAxes {
  std::string title, x_label, y_label;
  std::pair<double, double> x_range, y_range;  // the points are drawn inside these
};

// Throws std::invalid_argument (from the plot library) for an empty range.
cv::Mat3b basin_picture(const std::vector<BasinPoint>& points, const BasinAxes& axes, cv::Size size = {900, 600});

}  // namespace vservo::sil
