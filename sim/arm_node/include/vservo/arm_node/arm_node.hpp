// An arm controller on the bus, as a real arm's drive would be: the simulated arm of
// hal/simulated_arm, moved only by the controller's authenticated CameraVelocity samples, with
// its own command watchdog, publishing its joints (ArmJointPosition). It is what a controller
// whose arm is bus-only (hal/bus_only, the Cortex-M image, vs-controller's "arm: bus_only")
// drives, and it lets the controller process die without leaving an arm moving
// (docs/protocol.md, "Arm nodes"; docs/safety.md).
//
// The rules:
//  - joining: the node asks with a random nonce (ArmJoinRequest) and takes the session and the
//    freshness value of the next CameraVelocity sample only from an ArmJoinAnnounce that echoes
//    it, so no sample made before it asked is ever fresh to it; it asks again when another session
//    is announced (the controller restarted, or a host started a new session) and, free-running,
//    when no authentic CameraVelocity came for `rejoin_after_us`;
//  - motion: an authentic CameraVelocity is the arm's command; a forged, replayed or stale one is
//    refused and counted. A stopped arm (at start, after a stop, after its own watchdog) is
//    enabled again only by an authentic zero twist — the controller at rest — never in motion;
//  - stop: a stop from anyone (ControllerCommand code stop, its first frame well-formed) stops
//    the arm here too, as at the controller;
//  - watchdog: free-running, the arm integrates its held command between steps and stops by
//    itself once `command_timeout` passed without one (SimulatedArm);
//  - lockstep (period_s > 0): each authentic CameraVelocity moves the arm one period and is
//    answered at once by an ArmJointPosition, the tracker's cue to render the next image.
#pragma once

#include <cstdint>

#include "vservo/hal/can_bus.hpp"
#include "vservo/hal/random_source.hpp"
#include "vservo/hal/simulated_arm.hpp"
#include "vservo/protocol/aes128_cmac.hpp"
#include "vservo/protocol/message_catalogue.hpp"
#include "vservo/protocol/sample_assembler.hpp"
#include "vservo/protocol/sample_authentication.hpp"

namespace vservo::arm_node {

struct ArmNodeConfig {
  protocol::AesKey key{};
  double lockstep_period_s = 0.0;               // 0: free-running, on the caller's clock
  std::uint32_t telemetry_period_us = 20000;    // ArmJointPosition, free-running
  std::uint32_t join_retry_us = 200000;         // an unanswered join request is repeated
  std::uint32_t rejoin_after_us = 500000;       // free-running: no authentic CameraVelocity this long, ask again
};

struct ArmNodeCounters {
  std::uint32_t commands = 0;               // authentic CameraVelocity samples taken
  std::uint32_t refused_while_stopped = 0;  // authentic, but a motion the stopped arm did not start
  std::uint32_t arm_refusals = 0;           // commands the arm itself refused (a limit, singular)
  std::uint32_t stops = 0;                  // stop frames honoured
  std::uint32_t join_requests = 0;
  std::uint32_t joins = 0;                  // sessions joined
  protocol::ReceiveCounters rx{};           // authentication failures, repeats… of every stream
};

class ArmNode {
 public:
  ArmNode(hal::CanBus& bus, hal::SimulatedArm& arm, hal::RandomSource& random, const ArmNodeConfig& config);
  ArmNode(const ArmNode&) = delete;  // the receivers point at the channel
  ArmNode& operator=(const ArmNode&) = delete;
  ArmNode(ArmNode&&) = delete;
  ArmNode& operator=(ArmNode&&) = delete;
  ~ArmNode() = default;

  // Receives everything pending, moves the arm (free-running: by the time since the last step),
  // asks to join when it must, publishes its joints when due. `now_us` never decreases.
  void step(std::uint64_t now_us);

  bool joined() const { return joined_; }
  std::uint32_t session() const { return channel_.session(); }
  const ArmNodeCounters& counters() const { return counters_; }
  const hal::SimulatedArm& arm() const { return *arm_; }

 private:
  void route(const protocol::CanFrame& frame, std::uint64_t now_us);
  void on_velocity(std::uint64_t now_us);
  void on_session_announce(std::uint64_t now_us);
  void on_join_announce(std::uint64_t now_us);
  void ask_to_join(std::uint64_t now_us);
  void publish_joints();
  bool send(protocol::MessageIndex index, const protocol::SignalValues<double>& values, std::uint8_t& counter);

  hal::CanBus* bus_;
  hal::SimulatedArm* arm_;
  hal::RandomSource* random_;
  ArmNodeConfig config_;
  protocol::SecureChannel channel_;
  protocol::SampleAssembler<double> velocity_rx_;
  protocol::SampleAssembler<double> session_rx_;
  protocol::SampleAssembler<double> join_rx_;
  ArmNodeCounters counters_;

  bool started_ = false;
  std::uint64_t last_step_us_ = 0;
  bool joined_ = false;
  bool join_asked_ = false;
  std::uint32_t join_nonce_ = 0;
  std::uint64_t next_join_us_ = 0;
  std::uint64_t last_command_us_ = 0;
  std::uint64_t next_telemetry_us_ = 0;
  bool rejoin_now_ = false;
  std::uint8_t join_counter_ = 0;
  std::uint8_t joints_counter_ = 0;
  std::uint32_t handshake_freshness_ = 0;
};

}  // namespace vservo::arm_node
