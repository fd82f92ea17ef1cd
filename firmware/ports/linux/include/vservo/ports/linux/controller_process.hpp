// The firmware's Linux port as one process (vs-controller): the controller application of
// firmware/app with SocketCAN as its bus, the simulated arm (hal/simulated_arm) or a bus-only arm
// (hal/bus_only) behind its Arm, as its configuration file says (controller_settings.hpp), and
// either simulated time in lockstep with the tracker's images or the POSIX clock at a fixed
// period. Like ArduPilot's SITL, the control code is the firmware's own; only the HAL differs.
//
// Lockstep: one step per tracker image (its TrackingStatus frame) and one period of simulated
// motion inside that step (LockstepArm), so the joint state the step publishes is the pose of
// the next image; commands are acted on at once, without moving time.
// Free-running: one step per period on CLOCK_MONOTONIC (absolute deadlines); after each step the
// arm integrates the command over the period it is held.
#pragma once

#include <cstdint>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "vservo/app/controller.hpp"
#include "vservo/hal/bus_only_arm.hpp"
#include "vservo/hal/candump_log.hpp"
#include "vservo/hal/random_source.hpp"
#include "vservo/hal/lockstep_arm.hpp"
#include "vservo/hal/posix_clock.hpp"
#include "vservo/hal/simulated_arm.hpp"
#include "vservo/hal/simulated_clock.hpp"
#include "vservo/hal/socketcan_bus.hpp"
#include "vservo/ports/linux/controller_settings.hpp"
#include "vservo/ports/linux/lockstep_bus.hpp"
#include "vservo/ports/linux/recording_bus.hpp"

namespace vservo::linux_port {

enum class TimeMode { lockstep, free_running };

struct ControllerProcessOptions {
  std::string interface = "vcan0";
  TimeMode mode = TimeMode::lockstep;
  std::string config;     // the controller's configuration file; empty: default_controller_settings()
  int period_ms = 0;      // 0: the configuration's (default 20)
  std::uint64_t max_steps = 0;     // 0: until SIGINT/SIGTERM
  double idle_timeout_s = 0.0;     // lockstep: exit when no trigger for this long (0: never)
  std::string log_path;   // CSV of every step, empty for none
  std::string replay;     // a candump capture to replay in lockstep instead of listening
  std::string key_path;   // the bus key file; empty: the configuration's key_file
  bool quiet = false;
};

// What stopped the process, for its exit status and last log line.
enum class StopReason { signal, max_steps, idle_timeout, replay_done };

class ControllerProcess {
 public:
  // Reads the configuration, opens the CAN interface and builds the arm; throws std::runtime_error
  // (or hal::YamlError, hal::ArmParameterError) saying what failed.
  explicit ControllerProcess(const ControllerProcessOptions& options);
  ~ControllerProcess();
  ControllerProcess(const ControllerProcess&) = delete;
  ControllerProcess& operator=(const ControllerProcess&) = delete;

  // Runs until stopped; returns the process's exit status (0; for a replay, 0 when the controller
  // sent exactly the captured frames, 3 when it did not).
  int run();

 private:
  StopReason run_lockstep();
  void lockstep_step(StepTrigger trigger);
  int run_replay();
  StopReason run_free();
  int compare_replay(const std::vector<protocol::CanFrame>& expected, const std::vector<protocol::CanFrame>& sent) const;
  void after_step(std::uint64_t now_us);
  void log_state_change(std::uint64_t now_us);
  void shut_down(StopReason reason);

  hal::Arm& arm();

  ControllerProcessOptions options_;
  ControllerSettings settings_;
  std::uint32_t period_us_;
  hal::CandumpLog capture_;                  // the replay's capture (empty when live)
  std::unique_ptr<hal::RandomSource> random_;  // the session values: the kernel's, or the capture's
  hal::SocketCanBus socket_;
  RecordingBus recording_bus_;
  std::unique_ptr<LockstepBus> lockstep_bus_;
  // arm: simulated — the simulated arm, in lockstep through LockstepArm; arm: bus_only — BusOnlyArm.
  std::unique_ptr<hal::SimulatedArm> simulated_arm_;
  std::unique_ptr<hal::LockstepArm> lockstep_arm_;
  hal::BusOnlyArm bus_only_arm_;
  hal::SimulatedClock simulated_clock_;
  hal::PosixClock posix_clock_;
  std::unique_ptr<app::Controller<double>> controller_;
  std::ofstream log_;
  std::uint64_t steps_ = 0;
  protocol::SupervisorState logged_state_ = protocol::SupervisorState::idle;
  protocol::FaultCode logged_fault_ = protocol::FaultCode::none;
};

const char* to_string(StopReason reason);

}  // namespace vservo::linux_port
