// Forward kinematics and Jacobians of a 6R arm given by standard Denavit–Hartenberg parameters,
// with the camera on the flange (Spong, Hutchinson & Vidyasagar, "Robot Modeling and Control",
// 2006, §3.2 and §4.6; docs/simulation.md, "Arm").
#pragma once

#include <array>

#include "vservo/common/se3.hpp"
#include "vservo/hal/arm_parameters.hpp"

namespace vservo::hal {

class ArmKinematics {
 public:
  explicit ArmKinematics(const ArmParameters& parameters);

  // ⁰M₆ = A₁(q₁) ⋯ A₆(q₆), the flange (ViSP's end-effector frame e) in the base frame.
  Pose<double> base_M_flange(const Vector6d& q) const;
  Pose<double> base_M_camera(const Vector6d& q) const;

  // Geometric Jacobian of the flange in the base frame: (ṗ, ω) = J q̇ with ṗ the velocity of the
  // flange origin; column i is (z_{i−1} × (p₆ − p_{i−1}), z_{i−1}).
  Matrix6d flange_jacobian(const Vector6d& q) const;

  // q̇ → the camera twist (v, ω) in the camera frame, the twist of se3.hpp: moving with it for dt
  // takes ᵇMc to ᵇMc · exp(ξ dt).
  Matrix6d camera_jacobian(const Vector6d& q) const;

  const Pose<double>& flange_M_camera() const { return flange_M_camera_; }

 private:
  // ⁰M_i for i = 0 … 6.
  std::array<Pose<double>, 7> joint_frames(const Vector6d& q) const;

  std::array<DhJoint, 6> joints_;
  Pose<double> flange_M_camera_;
};

// A_i: the transform of frame i in frame i−1 for the joint position q.
Pose<double> dh_transform(const DhJoint& joint, double q);

}  // namespace vservo::hal
