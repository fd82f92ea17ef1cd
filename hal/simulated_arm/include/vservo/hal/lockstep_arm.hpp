// The simulated arm as a lockstep controller process drives it (vs-controller --mode
// lockstep): simulated time advances one control period per tracker image, and the tracker renders
// the next image from the joint state the controller publishes at the end of its step. For that
// image to be the one after the motion — as in the one-process SIL loop, which measures, commands
// and then integrates — the period's motion must happen inside the step, between the command and
// the publication. So a granted period is integrated at the command that follows the grant (the
// command is "this twist for one period"); a period granted but not used by a command (the arm not
// enabled) is integrated at end_period(). Commands outside a granted period only change what is held.
#pragma once

#include "vservo/hal/arm.hpp"
#include "vservo/hal/simulated_arm.hpp"

namespace vservo::hal {

class LockstepArm final : public hal::Arm {
 public:
  // `period_s` > 0; throws std::invalid_argument otherwise.
  LockstepArm(SimulatedArm& arm, double period_s);

  // The next command runs for one period.
  void grant_period() { granted_ = true; }
  // Integrates a granted period that no command used (the arm holds its last command or rest).
  void end_period();

  const SimulatedArm& arm() const { return *arm_; }

 private:
  hal::ArmStatus do_enable() override { return arm_->enable(); }
  void do_emergency_stop() override { arm_->emergency_stop(); }
  bool do_enabled() const override { return arm_->enabled(); }
  hal::ArmStatus do_command_camera_velocity(const hal::CameraTwist& twist) override;
  hal::ArmStatus do_command_joint_velocity(const hal::JointVector& velocity) override;
  hal::ArmStatus do_read_joint_state(hal::JointState& out) const override { return arm_->read_joint_state(out); }

  hal::ArmStatus run_granted(hal::ArmStatus status);

  SimulatedArm* arm_;
  double period_s_;
  bool granted_ = false;
};

}  // namespace vservo::hal
