// A camera twist turned into joint velocities, in three stages (docs/simulation.md, "Arm"):
//  1. the twist is saturated like ViSP's simulators do, scaling the whole vector by one factor so
//     that |v| ≤ max_translation_speed and |ω| ≤ max_rotation_speed (the direction is kept);
//  2. q̇ = Σ σ_i / (σ_i² + λ_i²) · v_i u_iᵀ ξ over the SVD J = Σ σ_i u_i v_iᵀ of the camera Jacobian,
//     damped least squares with a damping per singular value, λ_i² = λmax² (1 − (σ_i/ε)²) when
//     σ_i < ε and 0 otherwise (Chiaverini, "Singularity-robust task-priority redundancy resolution
//     for real-time kinematic control of robot manipulators", IEEE T-RA 13(3), 1997; the variable
//     damping of Nakamura & Hanafusa, ASME J. Dyn. Syst. 108, 1986): exact away from singularities,
//     bounded at them;
//  3. all joint speeds are scaled by one factor so that none exceeds its maximum.
#pragma once

#include "vservo/common/se3.hpp"
#include "vservo/hal/arm_kinematics.hpp"
#include "vservo/hal/arm_parameters.hpp"

namespace vservo::hal {

enum class ResolverStatus {
  ok,
  singular,       // the damped solution misses the saturated twist by more than singular_tolerance
  invalid_twist,  // NaN or infinity in the twist; the joint velocity is zero
};

struct ResolvedVelocity {
  Vector6d joint_velocity = Vector6d::Zero();  // rad/s, after all three stages
  ResolverStatus status = ResolverStatus::ok;
  Twist<double> saturated_twist = Twist<double>::Zero();  // stage 1
  Twist<double> achieved_twist = Twist<double>::Zero();   // J q̇ of the final joint velocity
  double twist_scale = 1.0;                               // stage 1 factor, in (0, 1]
  double joint_speed_scale = 1.0;                         // stage 3 factor, in (0, 1]
  double smallest_singular_value = 0.0;
  double largest_damping = 0.0;  // max λ_i
  // |ξ_sat − J q̇_dls| / |ξ_sat| of the damped solution before stage 3 (0 for a zero twist).
  double relative_residual = 0.0;
};

// Stage 1 alone: the factor s ∈ (0, 1] with s|v| ≤ max_translation and s|ω| ≤ max_rotation.
double twist_saturation_scale(const Twist<double>& twist, double max_translation, double max_rotation);

// Stage 3 alone: the factor s ∈ (0, 1] with s|q̇_i| ≤ max_i for every joint.
double joint_speed_scale(const Vector6d& joint_velocity, const Vector6d& max_speed);

class CameraVelocityResolver {
 public:
  explicit CameraVelocityResolver(const ArmParameters& parameters);

  ResolvedVelocity resolve(const Vector6d& q, const Twist<double>& camera_twist) const;

  const ArmKinematics& kinematics() const { return kinematics_; }

 private:
  ArmKinematics kinematics_;
  Vector6d max_joint_speed_;
  double max_translation_speed_;
  double max_rotation_speed_;
  double threshold_;
  double max_damping_;
  double singular_tolerance_;
};

}  // namespace vservo::hal
