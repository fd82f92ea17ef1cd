// One image as the host's pipeline carries it, from an image source to a measurement.
#pragma once

#include <optional>
#include <vector>

#include <opencv2/core.hpp>

#include "vservo/common/se3.hpp"

namespace vservo::source {

struct Frame {
  int index = 0;  // 0, 1, … in the order the source gave them
  // 8-bit grey at the camera's size; empty for a source that gives tracked points only.
  cv::Mat1b image;
  // Pixel positions (u, v) of the object's tracked points, in the order of the desired set, for
  // discrete moments (paper §2.3); empty when the source tracks none. A point the source lost is
  // left out: the set is then smaller than the desired one, never silently renumbered.
  std::vector<cv::Point2d> points;
  // What only a simulator knows, for logs and plots: the true camera pose when the image was
  // taken and the fraction of the object inside the image. A camera leaves them empty.
  std::optional<Pose<double>> true_cMo;
  std::optional<double> visible_fraction;
};

}  // namespace vservo::source
