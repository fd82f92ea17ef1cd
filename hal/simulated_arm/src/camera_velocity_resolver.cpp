#include "vservo/hal/camera_velocity_resolver.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/SVD>

namespace vservo::hal {

double twist_saturation_scale(const Twist<double>& twist, double max_translation, double max_rotation) {
  const double v = twist.head<3>().norm();
  const double w = twist.tail<3>().norm();
  double scale = 1.0;
  if (v > max_translation) scale = std::min(scale, max_translation / v);
  if (w > max_rotation) scale = std::min(scale, max_rotation / w);
  return scale;
}

double joint_speed_scale(const Vector6d& joint_velocity, const Vector6d& max_speed) {
  double scale = 1.0;
  for (int i = 0; i < 6; ++i) {
    const double speed = std::abs(joint_velocity(i));
    if (speed > max_speed(i)) scale = std::min(scale, max_speed(i) / speed);
  }
  return scale;
}

CameraVelocityResolver::CameraVelocityResolver(const ArmParameters& parameters)
    : kinematics_(parameters),
      max_joint_speed_(parameters.max_joint_speed),
      max_translation_speed_(parameters.max_translation_speed),
      max_rotation_speed_(parameters.max_rotation_speed),
      threshold_(parameters.singular_value_threshold),
      max_damping_(parameters.max_damping),
      singular_tolerance_(parameters.singular_tolerance) {}

ResolvedVelocity CameraVelocityResolver::resolve(const Vector6d& q, const Twist<double>& camera_twist) const {
  ResolvedVelocity out;
  if (!camera_twist.allFinite() || !q.allFinite()) {
    out.status = ResolverStatus::invalid_twist;
    return out;
  }
  out.twist_scale = twist_saturation_scale(camera_twist, max_translation_speed_, max_rotation_speed_);
  out.saturated_twist = out.twist_scale * camera_twist;

  const Matrix6d jacobian = kinematics_.camera_jacobian(q);
  const Eigen::JacobiSVD<Matrix6d> svd(jacobian, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Vector6d& sigma = svd.singularValues();
  const Vector6d projected = svd.matrixU().transpose() * out.saturated_twist;  // u_iᵀ ξ
  Vector6d gains;
  for (int i = 0; i < 6; ++i) {
    const double s = sigma(i);
    const double ratio = s / threshold_;
    const double damping2 = s < threshold_ ? max_damping_ * max_damping_ * (1.0 - ratio * ratio) : 0.0;
    out.largest_damping = std::max(out.largest_damping, std::sqrt(damping2));
    gains(i) = s / (s * s + damping2);  // > 0 denominator: σ ≥ ε > 0, or σ < ε and λ² > 0
  }
  out.smallest_singular_value = sigma(5);
  const Vector6d damped = svd.matrixV() * gains.cwiseProduct(projected);

  const double twist_norm = out.saturated_twist.norm();
  out.relative_residual = twist_norm > 0.0 ? (out.saturated_twist - jacobian * damped).norm() / twist_norm : 0.0;
  out.status = out.relative_residual > singular_tolerance_ ? ResolverStatus::singular : ResolverStatus::ok;

  out.joint_speed_scale = joint_speed_scale(damped, max_joint_speed_);
  out.joint_velocity = out.joint_speed_scale * damped;
  out.achieved_twist = jacobian * out.joint_velocity;
  return out;
}

}  // namespace vservo::hal
