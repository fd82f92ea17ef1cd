// The reprojection error of a model point tracked in the image (the KLT points of the hybrid
// tracker) and its two interaction rows. Normalised image coordinates; camera velocity
// v = (v, ω) in the camera frame, the pose moving as cMo ← exp(v)⁻¹ cMo.
//
// The model point X_o is at X = cMo X_o = (X, Y, Z) in the camera, imaged at x = X/Z, y = Y/Z;
// the error against its measured image (x*, y*) is e = (x − x*, y − y*), and (Chaumette &
// Hutchinson 2006, eq. 11)
//   L_x = [−1/Z, 0, x/Z, x y, −(1 + x²), y],
//   L_y = [0, −1/Z, y/Z, 1 + y², −x y, −x].
#pragma once

#include <Eigen/Core>

#include "vservo/common/se3.hpp"

namespace vservo::tracker {

// A model point (object frame, metres) and where it is measured (normalised coordinates).
struct PointObservation {
  Eigen::Vector3d point_o = Eigen::Vector3d::Zero();
  double x = 0.0;
  double y = 0.0;
};

struct PointReprojection {
  bool valid = false;  // false when the point is not in front of the camera
  Eigen::Vector2d error = Eigen::Vector2d::Zero();
  Eigen::Matrix<double, 2, 6> rows = Eigen::Matrix<double, 2, 6>::Zero();
};

PointReprojection point_reprojection(const PointObservation& observation, const Pose<double>& cMo);

}  // namespace vservo::tracker
