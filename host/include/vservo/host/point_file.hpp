// Tracked image points from a text file: one "u v" pixel pair a line; blank lines and lines
// starting with '#' are skipped. A malformed line is an error naming the file and the line.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace vservo {

class PointFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

std::vector<cv::Point2d> load_pixel_points(const std::string& path);

}  // namespace vservo
