#include "vservo/hal/inverse_kinematics.hpp"

#include <Eigen/Cholesky>

namespace vservo::hal {

namespace {

// The camera twist that takes the camera from `current` to `target` to first order: the
// translation and the θu of the rotation, both in the current camera frame (the frame of
// ArmKinematics::camera_jacobian).
Twist<double> pose_error(const Pose<double>& current, const Pose<double>& target) {
  const Pose<double> c_M_t = current.inverse() * target;
  Twist<double> e;
  e.head<3>() = c_M_t.translation();
  e.tail<3>() = theta_u(Eigen::Matrix3d(c_M_t.linear()));
  return e;
}

bool within_limits(const ArmParameters& p, const Vector6d& q) {
  return (q.array() >= p.joint_lower.array()).all() && (q.array() <= p.joint_upper.array()).all();
}

}  // namespace

std::optional<Vector6d> reach_camera_pose(const ArmParameters& parameters, const Pose<double>& base_M_camera,
                                          const Vector6d& seed, const InverseKinematicsSettings& settings) {
  const ArmKinematics kinematics(parameters);
  Vector6d q = seed;
  for (int k = 0; k < settings.max_iterations; ++k) {
    const Twist<double> e = pose_error(kinematics.base_M_camera(q), base_M_camera);
    if (e.head<3>().norm() <= settings.translation_tolerance && e.tail<3>().norm() <= settings.rotation_tolerance) {
      return within_limits(parameters, q) ? std::optional<Vector6d>(q) : std::nullopt;
    }
    const Matrix6d j = kinematics.camera_jacobian(q);
    const Matrix6d normal = j.transpose() * j + settings.damping * settings.damping * Matrix6d::Identity();
    Vector6d step = normal.ldlt().solve(j.transpose() * e);
    const double largest = step.cwiseAbs().maxCoeff();
    if (largest > settings.max_step) step *= settings.max_step / largest;
    q += step;
  }
  return std::nullopt;
}

}  // namespace vservo::hal
