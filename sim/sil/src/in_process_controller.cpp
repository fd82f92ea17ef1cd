#include "vservo/sil/in_process_controller.hpp"

#include <string>

#include "vservo/runner/servo_settings_sender.hpp"

namespace vservo::sil {

namespace {

using protocol::CommandCode;
using protocol::SupervisorState;

void check_link(const LinkStatus& status, const char* what) {
  if (!status.ok()) throw runner::StartError(std::string("cannot send ") + what + ": " + describe(status));
}

}  // namespace

InProcessController::InProcessController(hal::SimulatedArm& arm, const app::ControllerConfig<double>& config)
    : arm_(&arm),
      period_us_(config.period_us),
      clock_(0),
      bus_(clock_),
      controller_node_(bus_),
      host_node_(bus_),
      controller_(std::make_unique<app::Controller<double>>(controller_node_, arm, clock_, config)),
      link_(host_node_) {}

void InProcessController::exchange() {
  controller_->step();
  link_.poll();
}

void InProcessController::start(const runner::ServoSettings& settings, double desired_depth,
                                const measurement::Observation& desired) {
  const runner::SettingsStatus sent = runner::send_servo_settings(link_, settings, desired_depth, desired);
  if (!sent.ok()) throw runner::StartError(std::string("cannot send ") + sent.message + ": " + describe(sent.status));
  exchange();
  if (controller_->counters().commands_refused > 0) {
    throw runner::StartError("the controller refused a setting or the reference");
  }
  // The controller fixes s* and L* from the reference when it is enabled.
  check_link(link_.command(CommandCode::enable), "ControllerCommand enable");
  exchange();
  if (controller_->state() != SupervisorState::servoing) {
    throw runner::StartError(std::string("the controller did not start servoing: ") +
                             protocol::to_string(controller_->fault()));
  }
}

void InProcessController::note_image(runner::IterationRecord& r) { r.joints = arm_->joint_positions(); }

bool InProcessController::after_image() {
  exchange();
  // The arm then moves for the period the command is held, and simulated time with it.
  arm_->advance(period_us_ * 1e-6);
  clock_.advance(period_us_);
  return true;
}

void InProcessController::note_step(runner::IterationRecord& r) {
  r.state = controller_->state();
  r.fault = controller_->fault();
  r.error_known = true;
  r.error = controller_->error();
  r.error_norm = controller_->error_norm();
  r.velocity = controller_->velocity();
}

}  // namespace vservo::sil
