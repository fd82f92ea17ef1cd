// The arm of a controller that drives no motors itself: the commanded camera twist reaches a real
// arm only as the controller's CameraVelocity frames on the bus, authenticated (what an arm node
// on the same bus acts on: sim/arm_node). Enable and emergency stop keep their meaning for the
// supervisor; the joint state is a fixed position at rest (zero by default, which no joint limit
// of the Viper 850 refuses), since nothing here measures the arm, and the controller publishes no
// JointPosition for it (the arm node publishes its own). Firmware-safe: no heap, no exceptions.
// The Cortex-M image's arm and vs-controller's "arm: bus_only" (docs/controller.md).
#pragma once

#include "vservo/hal/arm.hpp"

namespace vservo::hal {

class BusOnlyArm final : public Arm {
 public:
  BusOnlyArm() = default;
  // `position` (rad) is the joint state reported: the arm's pose as installed, for the controller's
  // joint-limit check and its JointPosition telemetry.
  explicit BusOnlyArm(const JointVector& position) : position_(position) {}

  const CameraTwist& last_command() const { return command_; }

 private:
  ArmStatus do_enable() override {
    enabled_ = true;
    return ArmStatus::ok;
  }
  void do_emergency_stop() override {
    enabled_ = false;
    command_.setZero();
  }
  bool do_enabled() const override { return enabled_; }
  ArmStatus do_command_camera_velocity(const CameraTwist& twist) override {
    command_ = twist;
    return ArmStatus::ok;
  }
  // Joint-space commands need the arm's kinematics, which a bus-only controller has none of.
  ArmStatus do_command_joint_velocity(const JointVector& /*velocity*/) override { return ArmStatus::fault; }
  ArmStatus do_read_joint_state(JointState& out) const override {
    out = JointState{};
    out.position = position_;
    return ArmStatus::ok;
  }

  bool do_measures_joints() const override { return false; }

  JointVector position_ = JointVector::Zero();
  CameraTwist command_ = CameraTwist::Zero();
  bool enabled_ = false;
};

}  // namespace vservo::hal
