// The simulated 6R arm behind the HAL's Arm: it holds the last command and integrates it when told
// (advance), in lockstep with simulated time. The rules (docs/simulation.md, "Arm"):
// - a camera-twist command goes through the CameraVelocityResolver; during advance() the joint
//   velocity is re-resolved from the held twist at every sub-step (RK4, sub-steps ≤
//   max_integration_step), so the camera follows ᵇMc · exp(ξ t) and not a straight joint-space line;
//   the command returns singular (and still moves, with the bounded damped solution) when the
//   resolver reports singular;
// - a joint-velocity command is scaled, all joints by one factor, so that none exceeds its maximum
//   speed, and is then held constant;
// - look-ahead: a command is refused with ArmStatus::limit, and the arm stops, when holding its
//   joint velocity q̇ (as resolved at the present configuration) for limit_lookahead seconds would
//   take some joint outside [lower, upper], i.e. q_i + q̇_i · limit_lookahead ∉ [lower_i, upper_i];
// - a joint that reaches its limit during advance() stops there: the arm stops at the sub-step's
//   point of contact (every joint at the same fraction of the sub-step), holds zero velocity, and
//   the next command returns ArmStatus::limit without moving; later commands are judged afresh;
// - an emergency stop zeroes the velocity and refuses every command (not_enabled) until enable();
//   enable() also starts from rest and clears a pending limit report;
// - command watchdog: moving, the arm stops by itself once command_timeout seconds of advance()
//   passed without a command — exactly at that time, within a sub-step — and then behaves as after
//   an emergency stop (a controller that died leaves no arm moving).
#pragma once

#include "vservo/common/se3.hpp"
#include "vservo/hal/arm.hpp"
#include "vservo/hal/arm_kinematics.hpp"
#include "vservo/hal/arm_parameters.hpp"
#include "vservo/hal/camera_velocity_resolver.hpp"

namespace vservo::hal {

class SimulatedArm final : public hal::Arm {
 public:
  // Throws ArmParameterError for invalid parameters, std::invalid_argument when q0 is non-finite
  // or outside the joint limits.
  SimulatedArm(const ArmParameters& parameters, const Vector6d& q0);

  // Integrates the held command for dt ≥ 0 seconds (nothing moves when not enabled or stopped);
  // throws std::invalid_argument for a negative or non-finite dt, or one of more than 1e7 sub-steps.
  void advance(double dt);

  const Vector6d& joint_positions() const { return q_; }
  const Vector6d& joint_velocity() const { return velocity_; }  // applied now, rad/s
  Pose<double> base_M_camera() const { return resolver_.kinematics().base_M_camera(q_); }
  const ArmParameters& parameters() const { return parameters_; }
  const ArmKinematics& kinematics() const { return resolver_.kinematics(); }
  // The resolver's answer to the held camera twist at the present configuration.
  const ResolvedVelocity& last_resolution() const { return resolution_; }
  // True from the moment a joint stopped at its limit until the next command reports it.
  bool stopped_at_limit() const { return limit_reached_; }
  // How often the command watchdog stopped the arm.
  int command_watchdog_stops() const { return watchdog_stops_; }

 private:
  enum class Mode { stopped, joint_velocity, camera_twist };

  hal::ArmStatus do_enable() override;
  void do_emergency_stop() override;
  bool do_enabled() const override { return enabled_; }
  hal::ArmStatus do_command_camera_velocity(const hal::CameraTwist& twist) override;
  hal::ArmStatus do_command_joint_velocity(const hal::JointVector& velocity) override;
  hal::ArmStatus do_read_joint_state(hal::JointState& out) const override;

  void stop();
  bool within_limits(const Vector6d& q) const;
  bool lookahead_crosses_limit(const Vector6d& joint_velocity) const;
  Vector6d camera_rate(const Vector6d& q) const;
  Vector6d step(double h) const;
  void stop_at_limit(const Vector6d& next);
  void integrate(double dt);

  ArmParameters parameters_;
  CameraVelocityResolver resolver_;
  Vector6d q_;
  Vector6d velocity_ = Vector6d::Zero();
  Twist<double> twist_ = Twist<double>::Zero();
  ResolvedVelocity resolution_{};
  Mode mode_ = Mode::stopped;
  bool enabled_ = false;
  bool limit_reached_ = false;
  double since_command_ = 0.0;  // s of advance() since the last command
  int watchdog_stops_ = 0;
};

}  // namespace vservo::hal
