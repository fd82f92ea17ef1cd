// A test arm (STYLE.md, failure-injecting fakes): it moves the camera exactly as commanded
// (cMo ← exp(v dt)⁻¹ cMo each advance), reports settable joint states, and can be told to fail.
#pragma once

#include "vservo/common/se3.hpp"
#include "vservo/hal/arm.hpp"

namespace vservo::test {

class FakeArm final : public hal::Arm {
 public:
  explicit FakeArm(const Pose<double>& camera_to_object) : cMo_(camera_to_object) {}

  // Integrates the last command for dt seconds.
  void advance(double dt) {
    if (enabled_) cMo_ = twist_exp<double>(command_.cast<double>() * dt).inverse() * cMo_;
  }

  const Pose<double>& camera_to_object() const { return cMo_; }
  const hal::CameraTwist& last_command() const { return command_; }
  int commands() const { return commands_; }
  int emergency_stops() const { return emergency_stops_; }

  hal::JointState joints{};
  hal::ArmStatus fail_commands_with = hal::ArmStatus::ok;
  hal::ArmStatus fail_enable_with = hal::ArmStatus::ok;

 private:
  hal::ArmStatus do_enable() override {
    if (fail_enable_with != hal::ArmStatus::ok) return fail_enable_with;
    enabled_ = true;
    return hal::ArmStatus::ok;
  }
  void do_emergency_stop() override {
    ++emergency_stops_;
    command_.setZero();
    enabled_ = false;
  }
  bool do_enabled() const override { return enabled_; }
  hal::ArmStatus do_command_camera_velocity(const hal::CameraTwist& twist) override {
    ++commands_;
    if (fail_commands_with != hal::ArmStatus::ok) {
      command_.setZero();
      return fail_commands_with;
    }
    command_ = twist;
    return hal::ArmStatus::ok;
  }
  hal::ArmStatus do_command_joint_velocity(const hal::JointVector&) override { return hal::ArmStatus::fault; }
  hal::ArmStatus do_read_joint_state(hal::JointState& out) const override {
    out = joints;
    return hal::ArmStatus::ok;
  }

  Pose<double> cMo_;
  hal::CameraTwist command_ = hal::CameraTwist::Zero();
  bool enabled_ = false;
  int commands_ = 0;
  int emergency_stops_ = 0;
};

}  // namespace vservo::test
