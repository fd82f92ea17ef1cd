#include "vservo/ports/linux/controller_process.hpp"

#include <cinttypes>
#include <algorithm>
#include <stdexcept>
#include <vector>

#include "vservo/hal/candump_log.hpp"

#include "vservo/hal/key_file.hpp"
#include "vservo/hal/stop_signal.hpp"
#include "vservo/hal/system_random_source.hpp"
#include "vservo/ports/linux/captured_session_source.hpp"

namespace vservo::linux_port {

namespace {

bool same_frame(const protocol::CanFrame& a, const protocol::CanFrame& b) {
  if (a.id != b.id || a.length != b.length) return false;
  for (std::uint8_t k = 0; k < a.length; ++k) {
    if (a.data[k] != b.data[k]) return false;
  }
  return true;
}

ControllerSettings settings_of(const ControllerProcessOptions& o) {
  ControllerSettings s = o.config.empty() ? default_controller_settings() : read_controller_settings(o.config);
  if (o.period_ms > 0) s.config.period_us = static_cast<std::uint32_t>(o.period_ms) * 1000U;
  // The simulated arm's command watchdog must not fire between two steps of a healthy controller.
  const double period_s = static_cast<double>(s.config.period_us) * 1e-6;
  if (s.arm == ArmChoice::simulated && period_s >= s.arm_parameters.command_timeout) {
    throw std::runtime_error("the control period (" + std::to_string(s.config.period_us / 1000U) +
                             " ms) is not shorter than the arm's command_timeout (" +
                             std::to_string(s.arm_parameters.command_timeout) + " s): the arm would stop between steps");
  }
  if (!o.key_path.empty()) s.config.key = hal::read_key_file(o.key_path);
  if (!s.config.has_key()) {
    throw std::runtime_error("no bus key: give the installation's key file with --key FILE or key_file: in the "
                             "configuration (docs/controller.md)");
  }
  return s;
}

// The lockstep wait is sliced so that a stop signal or the idle timeout is seen promptly.
constexpr int kWaitSliceMs = 100;

}  // namespace

const char* to_string(StopReason reason) {
  switch (reason) {
    case StopReason::signal: return "stop signal";
    case StopReason::max_steps: return "step limit";
    case StopReason::idle_timeout: return "idle timeout";
    case StopReason::replay_done: return "end of the replay";
  }
  return "unknown";
}

ControllerProcess::ControllerProcess(const ControllerProcessOptions& options)
    : options_(options),
      settings_(settings_of(options)),
      period_us_(settings_.config.period_us),
      bus_only_arm_(settings_.home.cast<float>()),
      simulated_clock_(0) {
  if (settings_.arm == ArmChoice::simulated) {
    simulated_arm_ = std::make_unique<hal::SimulatedArm>(settings_.arm_parameters, settings_.home);
    lockstep_arm_ = std::make_unique<hal::LockstepArm>(*simulated_arm_, period_us_ * 1e-6);
  }
  if (!options_.replay.empty()) {
    options_.mode = TimeMode::lockstep;  // a capture is replayed step for step
    capture_ = hal::read_candump_log(options_.replay);
    if (!capture_.ok()) throw std::runtime_error(capture_.error);
    random_ = std::make_unique<CapturedSessionSource>(capture_.frames);
    lockstep_bus_ = std::make_unique<LockstepBus>(recording_bus_, -1);
  } else if (socket_.open(options_.interface)) {
    lockstep_bus_ = std::make_unique<LockstepBus>(socket_, socket_.native_handle());
  } else {
    throw std::runtime_error("cannot open CAN interface " + options_.interface + ": " + socket_.error());
  }
  if (!random_) random_ = std::make_unique<hal::SystemRandomSource>();
  app::ControllerConfig<double> config = settings_.config;
  if (options_.mode == TimeMode::lockstep) {
    config.joint_position_period_us = 0;  // the tracker waits for it after every image
    controller_ = std::make_unique<app::Controller<double>>(*lockstep_bus_, arm(), simulated_clock_, *random_, config);
  } else {
    controller_ = std::make_unique<app::Controller<double>>(socket_, arm(), posix_clock_, *random_, config);
  }
  if (!options_.log_path.empty()) {
    log_.open(options_.log_path);
    if (!log_) throw std::runtime_error(options_.log_path + ": cannot write the step log");
    log_ << "step,time_s,state,fault,error_norm,vx,vy,vz,wx,wy,wz,q1,q2,q3,q4,q5,q6\n";
    log_.precision(9);
  }
}

ControllerProcess::~ControllerProcess() = default;

hal::Arm& ControllerProcess::arm() {
  if (settings_.arm == ArmChoice::bus_only) return bus_only_arm_;
  if (options_.mode == TimeMode::lockstep) return *lockstep_arm_;
  return *simulated_arm_;
}

int ControllerProcess::run() {
  if (!options_.replay.empty()) return run_replay();
  hal::install_stop_handlers();
  if (!options_.quiet) {
    std::fprintf(stderr, "vs-controller: listening on %s (%s, period %u ms, %s arm %s)\n", options_.interface.c_str(),
                 options_.mode == TimeMode::lockstep ? "lockstep" : "free-running", period_us_ / 1000U,
                 settings_.arm == ArmChoice::simulated ? "simulated" : "bus-only", settings_.arm_parameters.name.c_str());
  }
  const StopReason reason = options_.mode == TimeMode::lockstep ? run_lockstep() : run_free();
  shut_down(reason);
  return 0;
}

// One lockstep step: a measurement moves the simulated world by one period inside the step.
void ControllerProcess::lockstep_step(StepTrigger trigger) {
  const bool measurement = trigger == StepTrigger::measurement;
  if (measurement && lockstep_arm_) lockstep_arm_->grant_period();
  controller_->step();
  after_step(simulated_clock_.now_us());
  if (measurement) {
    if (lockstep_arm_) lockstep_arm_->end_period();
    simulated_clock_.advance(period_us_);
  }
}

// Feeds the capture's frames from other nodes to the controller in their recorded order, stepping
// at each trigger as the live process did, and compares what it sends with what the live
// controller sent: the same code on the same inputs must give the same frames, bit for bit.
int ControllerProcess::run_replay() {
  std::vector<protocol::CanFrame> expected;
  for (const hal::ReceivedFrame& f : capture_.frames) {
    const protocol::MessageSpec* spec = protocol::find_message(f.frame.id);
    if (spec != nullptr && spec->sender == protocol::Node::controller) {
      expected.push_back(f.frame);
      continue;
    }
    const StepTrigger trigger = lockstep_bus_->push_frame(f);
    if (trigger != StepTrigger::none) lockstep_step(trigger);
  }
  shut_down(StopReason::replay_done);
  return compare_replay(expected, recording_bus_.sent());
}

StopReason ControllerProcess::run_lockstep() {
  double idle_s = 0.0;
  while (!hal::stop_requested()) {
    const StepTrigger trigger = lockstep_bus_->wait_for_trigger(kWaitSliceMs);
    if (trigger == StepTrigger::none) {
      idle_s += kWaitSliceMs * 1e-3;
      if (options_.idle_timeout_s > 0.0 && idle_s >= options_.idle_timeout_s) return StopReason::idle_timeout;
      continue;
    }
    idle_s = 0.0;
    lockstep_step(trigger);
    if (options_.max_steps > 0 && steps_ >= options_.max_steps) return StopReason::max_steps;
  }
  return StopReason::signal;
}

StopReason ControllerProcess::run_free() {
  std::uint64_t deadline = posix_clock_.now_us();
  while (!hal::stop_requested()) {
    posix_clock_.wait_until(deadline);
    deadline += period_us_;
    const std::uint64_t now = posix_clock_.now_us();
    controller_->step();
    after_step(now);
    // The arm then moves for the period the command is held: its integration (milliseconds of RK4
    // on a slow machine) comes after the step's frames are out, not between a deadline and them.
    if (simulated_arm_) simulated_arm_->advance(period_us_ * 1e-6);
    if (options_.max_steps > 0 && steps_ >= options_.max_steps) return StopReason::max_steps;
    // A step that overran its period does not try to catch up with a burst of steps.
    if (posix_clock_.now_us() > deadline) deadline = posix_clock_.now_us();
  }
  return StopReason::signal;
}

int ControllerProcess::compare_replay(const std::vector<protocol::CanFrame>& expected,
                                      const std::vector<protocol::CanFrame>& sent) const {
  const std::size_t n = std::min(expected.size(), sent.size());
  std::size_t first_difference = n;
  for (std::size_t k = 0; k < n && first_difference == n; ++k) {
    if (!same_frame(expected[k], sent[k])) first_difference = k;
  }
  const bool identical = first_difference == n && expected.size() == sent.size();
  std::fprintf(stderr, "vs-controller: replay of %s: %zu frames captured from the controller, %zu sent now: %s\n",
               options_.replay.c_str(), expected.size(), sent.size(), identical ? "identical" : "DIFFERENT");
  if (!identical && first_difference < n) {
    const protocol::MessageSpec* spec = protocol::find_message(expected[first_difference].id);
    std::fprintf(stderr, "vs-controller: first difference at controller frame %zu (%s)\n", first_difference,
                 spec != nullptr ? spec->name : "unknown");
  }
  return identical ? 0 : 3;
}

void ControllerProcess::after_step(std::uint64_t now_us) {
  ++steps_;
  log_state_change(now_us);
  if (!log_.is_open()) return;
  const Twist<double>& v = controller_->velocity();
  const hal::Vector6d q = simulated_arm_ ? simulated_arm_->joint_positions() : settings_.home;
  log_ << steps_ << ',' << static_cast<double>(now_us) * 1e-6 << ',' << protocol::to_string(controller_->state()) << ','
       << protocol::to_string(controller_->fault()) << ',' << controller_->error_norm();
  for (int k = 0; k < 6; ++k) log_ << ',' << v(k);
  for (int k = 0; k < 6; ++k) log_ << ',' << q(k);
  log_ << '\n';
}

void ControllerProcess::log_state_change(std::uint64_t now_us) {
  const protocol::SupervisorState state = controller_->state();
  const protocol::FaultCode fault = controller_->fault();
  if (state == logged_state_ && fault == logged_fault_) return;
  if (!options_.quiet) {
    std::fprintf(stderr, "vs-controller: t=%.3f s step %" PRIu64 ": %s -> %s%s%s\n", static_cast<double>(now_us) * 1e-6,
                 steps_, protocol::to_string(logged_state_), protocol::to_string(state),
                 fault != protocol::FaultCode::none ? ", fault: " : "",
                 fault != protocol::FaultCode::none ? protocol::to_string(fault) : "");
  }
  logged_state_ = state;
  logged_fault_ = fault;
}

void ControllerProcess::shut_down(StopReason reason) {
  // The arm stops before the process goes: nothing keeps moving it once the loop has ended.
  arm().emergency_stop();
  if (log_.is_open()) log_.flush();
  if (options_.quiet) return;
  const app::ControllerCounters& c = controller_->counters();
  std::fprintf(stderr,
               "vs-controller: %s: arm stopped after %" PRIu64
               " steps; measurements %u, CRC errors %u, counter repeats %u, counter jumps %u, "
               "wrong length %u, partial samples %u, out of range %u, unknown ids %u, stale %u, refused %u, "
               "authentication failures %u, sessions %u, standstill violations %u\n",
               to_string(reason), steps_, c.measurements, c.rx.crc_errors, c.rx.counter_repeats, c.rx.counter_jumps,
               c.rx.wrong_length, c.rx.partial_samples, c.rx.out_of_range, c.rx.unknown_id, c.stale_measurements,
               c.commands_refused, c.rx.authentication_failures, c.sessions_started, c.standstill_violations);
}

}  // namespace vservo::linux_port
