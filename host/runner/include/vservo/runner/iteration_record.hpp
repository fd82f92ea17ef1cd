// One line of a run's log: what was measured, what the controller did and, when a simulator says so,
// where the camera really was.
#pragma once

#include <Eigen/Core>

#include "vservo/common/se3.hpp"
#include "vservo/core/feature_set.hpp"
#include "vservo/protocol/wire_enums.hpp"

namespace vservo::runner {

struct IterationRecord {
  int iteration = 0;
  double time_s = 0.0;         // iteration × period: the run's own time
  double image_time_s = 0.0;   // CLOCK_REALTIME when the image was ready (candump's clock)
  double measure_ms = 0.0;     // the measurement of that image
  protocol::SupervisorState state = protocol::SupervisorState::idle;  // after the step
  protocol::FaultCode fault = protocol::FaultCode::none;
  bool error_known = false;  // the controller's s − s* is known here (in-process, not over CAN)
  FeatureVector<double> error = FeatureVector<double>::Zero();  // s − s* of this step
  double error_norm = 0.0;
  Twist<double> velocity = Twist<double>::Zero();  // commanded camera twist (v, ω), camera frame
  Eigen::Matrix<double, 6, 1> joints = Eigen::Matrix<double, 6, 1>::Zero();  // rad, at the image
  // Ground truth, when the image source knows it (a simulation): the camera pose when the image
  // was taken, and the camera's distance to the desired pose (c*Mc).
  bool truth_known = false;
  Pose<double> cMo = Pose<double>::Identity();
  double translation_error_m = 0.0;  // ‖t‖ of c*Mc: camera position in the desired camera frame
  double rotation_error_rad = 0.0;   // angle of c*Mc
  double visible_fraction = 1.0;     // of the object's area or points in the image (1/0 when unknown)
  int threshold = 0;                 // the binarisation threshold used (dense)
  // What the measurement made of the image: whether it found the object, and for a pose the
  // tracker's quality (edge sites fitted, the inliers' share of them, the fit's RMS residual).
  bool measured = false;
  int sites = 0;
  double inlier_ratio = 0.0;
  double residual_px = 0.0;
};

}  // namespace vservo::runner
