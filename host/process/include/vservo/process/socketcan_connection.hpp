// The controller as a separate process (vs-controller) on a SocketCAN interface, as the run loop
// reaches it from vs-tracker or from vs-sim over CAN (docs/hil.md). Start: the settings and the
// reference, then enable, sent again every 2 s until a heartbeat says servoing (or the timeout).
// Lockstep: after each image's frames, wait for the controller's step (its next JointPosition), so
// the next image is taken after that step's motion — the order of the one-process loop.
// Free-running: one image every period on the real clock, at the newest telemetry.
#pragma once

#include <cstdio>
#include <functional>
#include <memory>
#include <string>

#include "vservo/hal/argument_reader.hpp"
#include "vservo/hal/socketcan_bus.hpp"
#include "vservo/runner/controller_connection.hpp"

namespace vservo::process {

struct SocketCanOptions {
  std::string interface = "vcan0";
  bool lockstep = true;          // one image per controller step (simulated time); false: free-running
  double frame_period_s = 0.02;  // free-running image period
  double timeout_s = 10.0;       // how long to wait for the controller before giving up
  int watchdog_periods = 3;      // told to the controller (SetTarget)
  bool quiet = false;            // no log lines on stderr
  const char* log_name = "vs-tracker";  // the prefix of the log lines
  double rate_hz = 0.0;          // free-running image rate asked for; 0: one image per control period
  std::string key_path;          // the installation's bus key file (--key), which the controller has too
};

// Reads one of the bus options every host tool shares — --can IFACE, --mode lockstep|free,
// --rate HZ, --watchdog-periods N, --timeout S, --key FILE — into `options`; false when `arg` is none of them.
// Throws hal::UsageError for a bad value.
bool read_socketcan_option(hal::ArgumentReader& args, const std::string& arg, SocketCanOptions& options);

class SocketCanConnection final : public runner::ControllerConnection {
 public:
  // Opens the interface and reads the key file; throws std::runtime_error saying why it cannot.
  explicit SocketCanConnection(const SocketCanOptions& options);

  ControllerLink& link() override { return *link_; }
  void start(const runner::ServoSettings& settings, double desired_depth,
             const measurement::Observation& desired) override;
  bool before_image() override;
  void note_image(runner::IterationRecord& record) override;
  bool after_image() override;
  void note_step(runner::IterationRecord& record) override;
  void finish() override;
  const char* stop_reason() const override { return stop_reason_; }

 private:
  bool wait_until(const std::function<bool(const ControllerTelemetry&)>& arrived, double timeout_s);
  bool wait_for_telemetry(int joint_positions_after, double timeout_s);
  bool wait_for_heartbeat(int heartbeats_after, double timeout_s);
  bool open_session(double until_s);
  // Free-running: false once no heartbeat came for kHeartbeatSilenceS (the controller died or its
  // bus went away; it publishes one every 50 ms).
  bool controller_alive();
  // One line "NAME: …" on stderr unless quiet; `format` is always a literal of this class.
  template <typename... Args>
  void log(const char* format, Args... args) const {
    if (options_.quiet) return;
    std::fprintf(stderr, "%s: ", options_.log_name);
    std::fprintf(stderr, format, args...);  // NOLINT(cert-err33-c): a log line that fails is no reason to stop
    std::fputc('\n', stderr);
  }

  SocketCanOptions options_;
  hal::SocketCanBus bus_;
  std::unique_ptr<ControllerLink> link_;
  double next_frame_s_ = 0.0;
  int answered_ = 0;  // JointPosition samples before the current image's frames went out
  static constexpr double kHeartbeatSilenceS = 0.5;  // ten heartbeat periods
  int last_heartbeats_ = 0;
  double last_heartbeat_s_ = 0.0;
  const char* stop_reason_ = "the controller stopped answering";
  protocol::SupervisorState logged_state_ = protocol::SupervisorState::idle;
};

}  // namespace vservo::process
