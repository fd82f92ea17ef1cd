#include "vservo/sil/in_process_controller.hpp"

#include <random>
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

InProcessController::InProcessController(hal::SimulatedArm& arm, const app::ControllerConfig<double>& config,
                                         ControllerScalar scalar)
    : arm_(&arm),
      period_us_(config.period_us),
      clock_(0),
      bus_(clock_),
      controller_node_(bus_),
      host_node_(bus_),
      key_(config.has_key() ? config.key : ephemeral_key()),
      controller_(make_controller_under_test(scalar, controller_node_, arm, clock_, random_, with_key(config))),
      link_(host_node_, key_) {}

// Host and controller in one process share a key made for the run: nothing to keep, nothing on disk.
protocol::AesKey InProcessController::ephemeral_key() {
  std::random_device entropy;
  protocol::AesKey key{};
  for (std::uint8_t& b : key) b = static_cast<std::uint8_t>(entropy() & 0xFFU);
  key[0] = static_cast<std::uint8_t>(key[0] | 1U);  // never the zero key
  return key;
}

app::ControllerConfig<double> InProcessController::with_key(app::ControllerConfig<double> config) const {
  config.key = key_;
  return config;
}

void InProcessController::exchange() {
  controller_->step();
  link_.poll();
}

void InProcessController::start(const runner::ServoSettings& settings, double desired_depth,
                                const measurement::Observation& desired) {
  const LinkStatus request = link_.open_session();
  if (!request.ok()) throw runner::StartError(std::string("cannot send SessionRequest: ") + describe(request));
  exchange();
  if (link_.session_state() != SessionState::established) {
    throw runner::StartError("the controller did not announce the session asked for");
  }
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
