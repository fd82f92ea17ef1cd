#include "vservo/hal/lockstep_arm.hpp"

#include <cmath>
#include <stdexcept>

namespace vservo::hal {

LockstepArm::LockstepArm(SimulatedArm& arm, double period_s) : arm_(&arm), period_s_(period_s) {
  if (!(period_s > 0.0) || !std::isfinite(period_s)) throw std::invalid_argument("lockstep period must be > 0 s");
}

void LockstepArm::end_period() {
  if (granted_) run_granted(hal::ArmStatus::ok);
}

hal::ArmStatus LockstepArm::run_granted(hal::ArmStatus status) {
  if (granted_) {
    granted_ = false;
    arm_->advance(period_s_);
  }
  return status;
}

hal::ArmStatus LockstepArm::do_command_camera_velocity(const hal::CameraTwist& twist) {
  return run_granted(arm_->command_camera_velocity(twist));
}

hal::ArmStatus LockstepArm::do_command_joint_velocity(const hal::JointVector& velocity) {
  return run_granted(arm_->command_joint_velocity(velocity));
}

}  // namespace vservo::hal
