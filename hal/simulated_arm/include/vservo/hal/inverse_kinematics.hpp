// The joint configuration that puts the camera at a given pose: damped Newton steps on the camera
// Jacobian from a seed configuration (Spong, Hutchinson & Vidyasagar, "Robot Modeling and Control",
// 2006, §5.7; Nakamura & Hanafusa's damped least squares as in camera_velocity_resolver.hpp). It
// finds the solution branch nearest the seed, which is what places an arm at a start pose around a
// configuration it is taught in (docs/simulation.md, "Arm").
#pragma once

#include <optional>

#include "vservo/hal/arm_kinematics.hpp"

namespace vservo::hal {

struct InverseKinematicsSettings {
  int max_iterations = 200;
  double translation_tolerance = 1e-9;  // m
  double rotation_tolerance = 1e-9;     // rad
  double max_step = 0.2;                // rad: a joint moves at most this much per iteration
  double damping = 1e-3;                // λ of (JᵀJ + λ²I)⁻¹Jᵀ
};

// A configuration within the joint limits with ᵇMc(q) = base_M_camera, or nullopt when the
// iteration from the seed does not get there (out of reach, or only past a joint limit).
std::optional<Vector6d> reach_camera_pose(const ArmParameters& parameters, const Pose<double>& base_M_camera,
                                          const Vector6d& seed, const InverseKinematicsSettings& settings = {});

}  // namespace vservo::hal
