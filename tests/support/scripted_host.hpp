// The other end of the bus for application tests: a node that plays host and tracker through the
// host's real ControllerLink — settings, commands and measurements computed exactly from the fake
// arm's camera pose — with every send required to succeed, plus raw frames for fault injection.
#pragma once

#include <catch2/catch.hpp>

#include "planar_scene.hpp"
#include "test_key.hpp"
#include "vservo/hal/loopback_bus.hpp"
#include "vservo/host/controller_link.hpp"
#include "vservo/protocol/message_frames.hpp"

namespace vservo::test {

class ScriptedHost {
 public:
  explicit ScriptedHost(hal::LoopbackBus& bus, const protocol::AesKey& key = kTestKey) : node_(bus), link_(node_, key) {}

  // The session handshake: the request (a fixed nonce: the tests' captures are reproducible), one
  // controller step (`step`), the announcement.
  static constexpr std::uint32_t kTestNonce = 0x7E57A11CU;
  template <typename Step>
  void open_session(Step&& step) {
    require(link_.open_session(kTestNonce));
    step();
    receive();
    REQUIRE(link_.session_state() == SessionState::established);
  }
  ControllerLink& link() { return link_; }

  // Frames as given, for tests that inject bad or out-of-sequence samples.
  void send_frames(const protocol::EncodedSample& s) {
    for (int f = 0; f < s.frame_count; ++f) node_.send(s.frames[static_cast<std::size_t>(f)]);
  }
  void send_raw(const protocol::CanFrame& frame) { node_.send(frame); }

  void command(protocol::CommandCode code) { require(link_.command(code)); }
  // interaction_model: 0 L*, 1 L, 2 their mean (SelectMode.InteractionModel).
  void select_mode(protocol::ServoMode mode, int first = 0, int second = 0, int interaction_model = 2,
                   bool feed_forward = false) {
    MomentServoSelection selection;
    selection.mode = mode;
    selection.feed_forward = feed_forward;
    selection.interaction_model = interaction_model;
    selection.first_invariant = first;
    selection.second_invariant = second;
    require(link_.select(selection));
  }
  // The moment servo's plane-pose law (SelectMode.MomentLaw = 1): 2½D on the pose from the moments.
  void select_plane_pose_law() {
    MomentServoSelection selection;
    selection.plane_pose_law = true;
    require(link_.select(selection));
  }
  void set_gain(double lambda) { require(link_.set_gain(lambda, lambda, 0.0)); }
  void set_limits(double linear, double angular, double condition) {
    require(link_.set_limits(linear, angular, condition));
  }
  void set_target(double depth, double threshold, int steps, int watchdog_periods) {
    require(link_.set_target({depth, threshold, steps, watchdog_periods}));
  }
  void desired_moments(const MomentSet<double>& m) { require(link_.desired_moments(m)); }
  void moments(const MomentSet<double>& m) { require(link_.moments(m)); }
  void pose(protocol::MessageIndex index, const Pose<double>& cMo, double inlier_ratio = 0.95) {
    if (index == protocol::kDesiredPose) {
      require(link_.desired_pose(cMo));
    } else {
      require(link_.pose(cMo, inlier_ratio, 0.0, 120));
    }
  }
  void tracking(protocol::TrackingState state) { require(link_.tracking(state, 0, 0.0)); }

  // Decodes everything the controller published since the last call.
  void receive() {
    link_.poll();
    const ControllerTelemetry& t = link_.telemetry();
    heartbeat_state = t.state;
    heartbeat_fault = t.fault;
    heartbeats = t.heartbeats;
    velocities = t.velocities;
    joint_positions = t.joint_positions;
    if (t.counter_reports > 0) crc_errors_reported = t.crc_errors;
    velocity = t.camera_velocity;
  }

  protocol::SupervisorState heartbeat_state = protocol::SupervisorState::idle;
  protocol::FaultCode heartbeat_fault = protocol::FaultCode::none;
  int heartbeats = 0;
  int velocities = 0;
  int joint_positions = 0;
  double crc_errors_reported = -1;
  Twist<double> velocity = Twist<double>::Zero();
  const protocol::ReceiveCounters& counters() const { return link_.receive_counters(); }

 private:
  static void require(const LinkStatus& status) {
    INFO("send: " << describe(status));
    REQUIRE(status.ok());
  }

  hal::LoopbackNode node_;
  ControllerLink link_;
};

}  // namespace vservo::test
