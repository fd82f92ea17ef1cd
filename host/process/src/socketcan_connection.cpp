#include "vservo/process/socketcan_connection.hpp"

#include <poll.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <stdexcept>

#include "vservo/hal/key_file.hpp"
#include "vservo/hal/stop_signal.hpp"
#include "vservo/hal/tool_main.hpp"
#include "vservo/runner/servo_settings_sender.hpp"

namespace vservo::process {

namespace {

using protocol::CommandCode;
using protocol::SupervisorState;

constexpr double kStartRetryS = 2.0;  // an enable that got no answer is sent again after this long

double monotonic_s() {
  timespec t{};
  clock_gettime(CLOCK_MONOTONIC, &t);
  return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
}

void sleep_until_monotonic(double t_s) {
  timespec t{};
  t.tv_sec = static_cast<time_t>(t_s);
  t.tv_nsec = static_cast<long>((t_s - static_cast<double>(t.tv_sec)) * 1e9);
  (void)clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &t, nullptr);  // EINTR: the loop sees the stop signal
}

}  // namespace

bool read_socketcan_option(hal::ArgumentReader& args, const std::string& arg, SocketCanOptions& o) {
  if (arg == "--can") {
    o.interface = args.value(arg);
  } else if (arg == "--mode") {
    const std::string mode = args.value(arg);
    if (mode != "lockstep" && mode != "free") {
      throw hal::UsageError{"--mode: expected lockstep or free, got '" + mode + "'"};
    }
    o.lockstep = mode == "lockstep";
  } else if (arg == "--rate") {
    o.rate_hz = args.number(arg, 0.0, 1000.0);
  } else if (arg == "--watchdog-periods") {
    o.watchdog_periods = static_cast<int>(args.integer(arg, 1, 255));
  } else if (arg == "--timeout") {
    o.timeout_s = args.number(arg, 0.0, 3600.0);
  } else if (arg == "--key") {
    o.key_path = args.value(arg);
  } else {
    return false;
  }
  return true;
}

SocketCanConnection::SocketCanConnection(const SocketCanOptions& options) : options_(options) {
  if (options_.key_path.empty()) {
    throw std::runtime_error("no bus key: give the installation's key file with --key FILE (the controller's "
                             "key_file; docs/protocol.md, \"Authentication\")");
  }
  const protocol::AesKey key = hal::read_key_file(options_.key_path);
  if (!bus_.open(options_.interface)) {
    throw std::runtime_error("cannot open CAN interface " + options_.interface + ": " + bus_.error());
  }
  link_ = std::make_unique<ControllerLink>(bus_, key);
  hal::install_stop_handlers();
}

// Waits up to timeout_s, polling the bus, until `arrived` holds for the telemetry.
bool SocketCanConnection::wait_until(const std::function<bool(const ControllerTelemetry&)>& arrived,
                                     double timeout_s) {
  const double deadline = monotonic_s() + timeout_s;
  for (;;) {
    link_->poll();
    if (arrived(link_->telemetry())) return true;
    const double left = deadline - monotonic_s();
    if (left <= 0.0 || hal::stop_requested()) return false;
    pollfd fd{bus_.native_handle(), POLLIN, 0};
    (void)::poll(&fd, 1, static_cast<int>(std::ceil(std::min(left, 0.05) * 1e3)));
  }
}

// True once more than `joint_positions_after` JointPosition samples have arrived (then also takes
// whatever else the step published).
bool SocketCanConnection::wait_for_telemetry(int joint_positions_after, double timeout_s) {
  const bool arrived = wait_until(
      [joint_positions_after](const ControllerTelemetry& t) { return t.joint_positions > joint_positions_after; },
      timeout_s);
  if (arrived) link_->poll();
  return arrived;
}

// Asks for a new session and waits until the controller announces it (or the time is up).
bool SocketCanConnection::open_session(double until_s) {
  if (link_->session_state() == SessionState::established) return true;
  const LinkStatus request = link_->open_session();
  if (!request.ok()) throw runner::StartError(std::string("cannot send SessionRequest: ") + describe(request));
  const bool established = wait_until([this](const ControllerTelemetry& /*t*/) {
    return link_->session_state() == SessionState::established;
  }, until_s - monotonic_s());
  if (established) log("session %08x with the controller on %s", link_->session(), options_.interface.c_str());
  return established;
}

bool SocketCanConnection::wait_for_heartbeat(int heartbeats_after, double timeout_s) {
  return wait_until([heartbeats_after](const ControllerTelemetry& t) { return t.heartbeats > heartbeats_after; },
                    timeout_s);
}

void SocketCanConnection::start(const runner::ServoSettings& settings, double desired_depth,
                                const measurement::Observation& desired) {
  const double deadline = monotonic_s() + options_.timeout_s;
  while (monotonic_s() < deadline && !hal::stop_requested()) {
    if (!open_session(std::min(deadline, monotonic_s() + kStartRetryS))) continue;
    const runner::SettingsStatus sent =
        runner::send_servo_settings(*link_, settings, desired_depth, desired, options_.watchdog_periods);
    if (!sent.ok()) throw runner::StartError(std::string("cannot send ") + sent.message + ": " + describe(sent.status));
    const LinkStatus enable = link_->command(CommandCode::enable);
    if (!enable.ok()) throw runner::StartError(std::string("cannot send enable: ") + describe(enable));
    const double retry = std::min(deadline, monotonic_s() + kStartRetryS);
    while (monotonic_s() < retry && !hal::stop_requested()) {
      // The state comes with the heartbeat, the last frame of a step's publication: wait for the
      // next one itself (waiting for the JointPosition before it and polling once can miss it by a
      // fraction of a millisecond, and then the first image goes out a period late — past the
      // watchdog's grace when W is 1).
      wait_for_heartbeat(link_->telemetry().heartbeats, retry - monotonic_s());
      const ControllerTelemetry& t = link_->telemetry();
      if (t.heartbeats > 0 && t.state == SupervisorState::servoing && t.joint_positions > 0) {
        log("controller on %s servoing (%s)", options_.interface.c_str(), options_.lockstep ? "lockstep" : "free-running");
        logged_state_ = t.state;
        next_frame_s_ = monotonic_s();
        last_heartbeats_ = t.heartbeats;
        last_heartbeat_s_ = next_frame_s_;
        return;
      }
      if (t.heartbeats > 0 && t.state == SupervisorState::fault) {
        throw runner::StartError(std::string("the controller refused to start: ") + protocol::to_string(t.fault));
      }
    }
  }
  if (hal::stop_requested()) throw runner::StartError("stopped by a signal while starting");
  throw runner::StartError("no controller answered on " + options_.interface + " within " +
                           std::to_string(options_.timeout_s) + " s (is vs-controller running there?)");
}

bool SocketCanConnection::before_image() {
  if (hal::stop_requested()) return false;
  if (!options_.lockstep) {
    sleep_until_monotonic(next_frame_s_);
    next_frame_s_ = std::max(next_frame_s_ + options_.frame_period_s, monotonic_s());  // late frames do not bunch up
    link_->poll();
  }
  return !hal::stop_requested();
}

void SocketCanConnection::note_image(runner::IterationRecord& r) {
  r.joints = link_->telemetry().joint_position;
  answered_ = link_->telemetry().joint_positions;
}

bool SocketCanConnection::after_image() {
  if (link_->session_state() == SessionState::lost) {
    stop_reason_ = "the controller announced another session (it restarted, or another host opened one)";
    return false;
  }
  if (!options_.lockstep) return controller_alive();
  if (wait_for_telemetry(answered_, options_.timeout_s)) return true;
  stop_reason_ = hal::stop_requested() ? "stop signal" : "the controller stopped answering";
  return false;
}

bool SocketCanConnection::controller_alive() {
  const int heartbeats = link_->telemetry().heartbeats;
  const double now = monotonic_s();
  if (heartbeats != last_heartbeats_) {
    last_heartbeats_ = heartbeats;
    last_heartbeat_s_ = now;
    return true;
  }
  if (now - last_heartbeat_s_ <= kHeartbeatSilenceS) return true;
  stop_reason_ = "the controller stopped answering (no heartbeat for 0.5 s)";
  return false;
}

void SocketCanConnection::note_step(runner::IterationRecord& r) {
  const ControllerTelemetry& t = link_->telemetry();
  r.state = t.state;
  r.fault = t.fault;
  r.error_norm = t.error_norm;
  r.velocity = t.camera_velocity;
  if (r.state != logged_state_) {
    log("image %d: controller %s -> %s%s%s", r.iteration, protocol::to_string(logged_state_),
        protocol::to_string(r.state), r.fault != protocol::FaultCode::none ? ", fault: " : "",
        r.fault != protocol::FaultCode::none ? protocol::to_string(r.fault) : "");
    logged_state_ = r.state;
  }
}

void SocketCanConnection::finish() {
  // Whatever ended the run, the controller is left idle: zero velocity, nothing moving.
  (void)link_->command(CommandCode::disable);
}

}  // namespace vservo::process
