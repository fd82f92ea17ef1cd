// The initial pose cMo of a model from at least four 2D–3D point correspondences (the user clicks
// known model points, or a file lists them), by OpenCV's solvePnP: SQPnP (globally optimal, planar
// or not; EPnP if it fails) for a start, then Levenberg–Marquardt on the reprojection error
// (SOLVEPNP_ITERATIVE). Lens distortion of the camera is taken into account.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "vservo/common/se3.hpp"
#include "vservo/host/camera_intrinsics.hpp"
#include "vservo/tracker/point_correspondence.hpp"

namespace vservo::tracker {

struct PoseFromPointsResult {
  std::optional<Pose<double>> pose;  // cMo
  double rms_reprojection_px = 0.0;  // of the returned pose over all correspondences
  std::string error;                 // why there is no pose, empty when there is one
};

// Refuses, with a message, input from which no unique pose follows: fewer than 4 correspondences,
// non-finite values, two correspondences on the same model point, model points on one line, image
// points on one line, or a solution that puts a model point behind the camera.
PoseFromPointsResult pose_from_points(const std::vector<PointCorrespondence>& correspondences,
                                      const CameraIntrinsics& camera);

}  // namespace vservo::tracker
