// A model point and where it is seen: the input of the initial pose (pose_from_points).
#pragma once

#include <Eigen/Core>

namespace vservo::tracker {

struct PointCorrespondence {
  Eigen::Vector3d object;  // in the object frame, metres
  Eigen::Vector2d pixel;   // its image (u, v): column and row, pixel centres at integers
};

}  // namespace vservo::tracker
