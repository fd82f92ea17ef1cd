// The arm as the controller drives it: enable, emergency stop, a camera-velocity or joint-velocity
// command, and the joint state. A backend converts a camera twist to joint velocities with its own
// kinematics (the simulated arm of sim/, a real arm's driver). Single precision: what an FPU target
// computes in, and 1e-7 relative is far below any arm's resolution.
#pragma once

#include <cstdint>

#include <Eigen/Core>

namespace vservo::hal {

inline constexpr int kJointCount = 6;
using JointVector = Eigen::Matrix<float, kJointCount, 1>;
using CameraTwist = Eigen::Matrix<float, 6, 1>;  // (v, ω) of the camera, camera frame, m/s and rad/s

struct JointState {
  JointVector position = JointVector::Zero();  // rad
  JointVector velocity = JointVector::Zero();  // rad/s
};

enum class ArmStatus : std::uint8_t {
  ok,
  not_enabled,      // motion commanded before enable (or after an emergency stop)
  invalid_command,  // NaN, infinity
  limit,            // the command would violate a joint limit; the arm stopped
  singular,         // no joint velocity realises the camera twist (wrist singularity)
  fault,            // the arm or its driver failed
};

constexpr const char* to_string(ArmStatus status) {
  switch (status) {
    case ArmStatus::ok: return "ok";
    case ArmStatus::not_enabled: return "not enabled";
    case ArmStatus::invalid_command: return "invalid command";
    case ArmStatus::limit: return "joint limit";
    case ArmStatus::singular: return "singular configuration";
    case ArmStatus::fault: return "arm fault";
  }
  return "unknown";
}

class Arm {
 public:
  virtual ~Arm() = default;

  ArmStatus enable() { return do_enable(); }
  // Stops at once and refuses motion until enabled again.
  void emergency_stop() { do_emergency_stop(); }
  bool enabled() const { return do_enabled(); }

  ArmStatus command_camera_velocity(const CameraTwist& twist) {
    if (!twist.allFinite()) return ArmStatus::invalid_command;
    if (!enabled()) return ArmStatus::not_enabled;
    return do_command_camera_velocity(twist);
  }
  ArmStatus command_joint_velocity(const JointVector& velocity) {
    if (!velocity.allFinite()) return ArmStatus::invalid_command;
    if (!enabled()) return ArmStatus::not_enabled;
    return do_command_joint_velocity(velocity);
  }
  ArmStatus read_joint_state(JointState& out) const { return do_read_joint_state(out); }
  // False for an arm the controller only commands over the bus (its joint state is then not a
  // measurement, and the controller publishes none).
  bool measures_joints() const { return do_measures_joints(); }

 private:
  virtual ArmStatus do_enable() = 0;
  virtual void do_emergency_stop() = 0;
  virtual bool do_enabled() const = 0;
  virtual ArmStatus do_command_camera_velocity(const CameraTwist& twist) = 0;
  virtual ArmStatus do_command_joint_velocity(const JointVector& velocity) = 0;
  virtual ArmStatus do_read_joint_state(JointState& out) const = 0;
  virtual bool do_measures_joints() const { return true; }
};

}  // namespace vservo::hal
