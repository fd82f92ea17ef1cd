// The arm of the controller fuzzer: an hal::Arm whose answers the fuzzed input decides (enable and
// command refused or accepted, joints anywhere, NaN included) and that records what it was told,
// so that the harness can check the twist the controller commanded. No kinematics: the simulated
// arm's SVDs would take most of each execution and add nothing to the controller's input path.
#pragma once

#include "vservo/hal/arm.hpp"

namespace vservo::fuzz {

class ScriptedArm final : public hal::Arm {
 public:
  hal::ArmStatus enable_answer = hal::ArmStatus::ok;
  hal::ArmStatus command_answer = hal::ArmStatus::ok;
  hal::ArmStatus read_answer = hal::ArmStatus::ok;
  hal::JointState joints;

  // What reached the backend: the base class refuses non-finite twists before it.
  hal::CameraTwist last_twist = hal::CameraTwist::Zero();
  unsigned commands = 0;

 private:
  hal::ArmStatus do_enable() override {
    if (enable_answer == hal::ArmStatus::ok) enabled_ = true;
    return enable_answer;
  }
  void do_emergency_stop() override {
    enabled_ = false;
    last_twist.setZero();
  }
  bool do_enabled() const override { return enabled_; }
  hal::ArmStatus do_command_camera_velocity(const hal::CameraTwist& twist) override {
    last_twist = twist;
    ++commands;
    return command_answer;
  }
  hal::ArmStatus do_command_joint_velocity(const hal::JointVector& /*velocity*/) override { return command_answer; }
  hal::ArmStatus do_read_joint_state(hal::JointState& out) const override {
    if (read_answer == hal::ArmStatus::ok) out = joints;
    return read_answer;
  }

  bool enabled_ = false;
};

}  // namespace vservo::fuzz
