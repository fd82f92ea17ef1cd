// The arm of the controller fuzzer: an hal::Arm whose answers the fuzzed input decides (enable and
// command refused or accepted, joints anywhere, NaN included) and that records what it was told,
// so that the harness can check the twist the controller commanded. No kinematics: the simulated
// arm's SVDs would take most of each execution and add nothing to the controller's input path.
#pragma once

#include "vservo/hal/arm.hpp"

namespace vservo::fuzz {

class ScriptedArm final : public hal::Arm {
 public:
  void set_enable_answer(hal::ArmStatus status) { enable_answer_ = status; }
  void set_command_answer(hal::ArmStatus status) { command_answer_ = status; }
  void set_read_answer(hal::ArmStatus status) { read_answer_ = status; }
  hal::JointState& joints() { return joints_; }

  // What reached the backend: the base class refuses non-finite twists before it.
  const hal::CameraTwist& last_twist() const { return last_twist_; }
  unsigned commands() const { return commands_; }

 private:
  hal::ArmStatus do_enable() override {
    if (enable_answer_ == hal::ArmStatus::ok) enabled_ = true;
    return enable_answer_;
  }
  void do_emergency_stop() override {
    enabled_ = false;
    last_twist_.setZero();
  }
  bool do_enabled() const override { return enabled_; }
  hal::ArmStatus do_command_camera_velocity(const hal::CameraTwist& twist) override {
    last_twist_ = twist;
    ++commands_;
    return command_answer_;
  }
  hal::ArmStatus do_command_joint_velocity(const hal::JointVector& /*velocity*/) override { return command_answer_; }
  hal::ArmStatus do_read_joint_state(hal::JointState& out) const override {
    if (read_answer_ == hal::ArmStatus::ok) out = joints_;
    return read_answer_;
  }

  hal::ArmStatus enable_answer_ = hal::ArmStatus::ok;
  hal::ArmStatus command_answer_ = hal::ArmStatus::ok;
  hal::ArmStatus read_answer_ = hal::ArmStatus::ok;
  hal::JointState joints_;
  hal::CameraTwist last_twist_ = hal::CameraTwist::Zero();
  unsigned commands_ = 0;
  bool enabled_ = false;
};

}  // namespace vservo::fuzz
