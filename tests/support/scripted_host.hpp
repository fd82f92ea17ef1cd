// The other end of the bus for application tests: a node that plays host and tracker — sends the
// settings and commands, and measurements computed exactly from the fake arm's camera pose — and
// decodes what the controller publishes.
#pragma once

#include <vector>

#include "planar_scene.hpp"
#include "vservo/hal/loopback_bus.hpp"
#include "vservo/protocol/message_catalogue.hpp"
#include "vservo/protocol/moment_codec.hpp"
#include "vservo/protocol/pose_codec.hpp"
#include "vservo/protocol/sample_assembler.hpp"

namespace vservo::test {

class ScriptedHost {
 public:
  explicit ScriptedHost(hal::LoopbackBus& bus) : node_(bus) {}

  void send(protocol::MessageIndex index, const protocol::SignalValues<double>& values) {
    const protocol::EncodedSample s = protocol::encode_sample(protocol::message(index), values, next(index));
    REQUIRE(s.status == protocol::FrameStatus::ok);
    send_frames(s);
  }
  void send_frames(const protocol::EncodedSample& s) {
    for (int f = 0; f < s.frame_count; ++f) node_.send(s.frames[static_cast<std::size_t>(f)]);
  }
  void send_raw(const protocol::CanFrame& frame) { node_.send(frame); }

  void command(protocol::CommandCode code) {
    protocol::SignalValues<double> v{};
    v[protocol::kCommandCode] = static_cast<double>(code);
    send(protocol::kControllerCommand, v);
  }
  void select_mode(protocol::ServoMode mode, int first = 0, int second = 0) {
    protocol::SignalValues<double> v{};
    v[protocol::kSelectServoMode] = static_cast<double>(mode);
    v[protocol::kSelectInteraction] = 2;  // mean of L* and L
    v[protocol::kSelectFirstInvariant] = first;
    v[protocol::kSelectSecondInvariant] = second;
    send(protocol::kSelectMode, v);
  }
  void set_gain(double lambda) {
    protocol::SignalValues<double> v{};
    v[protocol::kGainZero] = lambda;
    v[protocol::kGainInfinity] = lambda;
    send(protocol::kSetGain, v);
  }
  void set_limits(double linear, double angular, double condition) {
    protocol::SignalValues<double> v{};
    v[protocol::kMaxLinearSpeed] = linear;
    v[protocol::kMaxAngularSpeed] = angular;
    v[protocol::kMaxCondition] = condition;
    send(protocol::kSetLimits, v);
  }
  void set_target(double depth, double threshold, int steps, int watchdog_periods) {
    protocol::SignalValues<double> v{};
    v[protocol::kTargetDepth] = depth;
    v[protocol::kTargetThreshold] = threshold;
    v[protocol::kTargetSteps] = steps;
    v[protocol::kTargetWatchdog] = watchdog_periods;
    send(protocol::kSetTarget, v);
  }
  void desired_moments(const MomentSet<double>& m) { send_moments(protocol::kDesiredMoments, m); }
  void moments(const MomentSet<double>& m) { send_moments(protocol::kMomentSample, m); }
  void send_moments(protocol::MessageIndex index, const MomentSet<double>& m) {
    const protocol::EncodedSample s = protocol::encode_moments(protocol::message(index), m, next(index));
    REQUIRE(s.status == protocol::FrameStatus::ok);
    send_frames(s);
  }
  void pose(protocol::MessageIndex index, const Pose<double>& cMo, double inlier_ratio = 0.95) {
    protocol::PoseSample<double> p;
    p.translation = cMo.translation();
    p.theta_u = theta_u(Eigen::Matrix3d(cMo.linear()));
    p.inlier_ratio = inlier_ratio;
    p.sites = 120;
    const protocol::EncodedSample s = protocol::encode_pose(protocol::message(index), p, next(index));
    REQUIRE(s.status == protocol::FrameStatus::ok);
    send_frames(s);
  }
  void tracking(protocol::TrackingState state) {
    protocol::SignalValues<double> v{};
    v[protocol::kTrackingState] = static_cast<double>(state);
    send(protocol::kTrackingStatus, v);
  }

  // Decodes everything the controller published since the last call.
  void receive() {
    hal::ReceivedFrame r;
    while (node_.receive(r)) {
      if (r.frame.id == protocol::id_of(protocol::kControllerHeartbeat) &&
          heartbeat_rx_.accept(r.frame, counters_) == protocol::SampleEvent::complete) {
        heartbeat_state = static_cast<protocol::SupervisorState>(heartbeat_rx_.values()[protocol::kHeartbeatState]);
        heartbeat_fault = static_cast<protocol::FaultCode>(heartbeat_rx_.values()[protocol::kHeartbeatFault]);
        ++heartbeats;
      }
      if (r.frame.id == protocol::id_of(protocol::kCameraVelocity) &&
          velocity_rx_.accept(r.frame, counters_) == protocol::SampleEvent::complete) {
        for (int k = 0; k < 6; ++k) velocity(k) = velocity_rx_.values()[static_cast<std::size_t>(protocol::kVx + k)];
        ++velocities;
      }
      if (r.frame.id == protocol::id_of(protocol::kFaultCounters) &&
          counters_rx_.accept(r.frame, counters_) == protocol::SampleEvent::complete) {
        crc_errors_reported = counters_rx_.values()[protocol::kCrcErrors];
      }
    }
  }

  protocol::SupervisorState heartbeat_state = protocol::SupervisorState::idle;
  protocol::FaultCode heartbeat_fault = protocol::FaultCode::none;
  int heartbeats = 0;
  int velocities = 0;
  double crc_errors_reported = -1;
  Twist<double> velocity = Twist<double>::Zero();
  const protocol::ReceiveCounters& counters() const { return counters_; }

 private:
  std::uint8_t next(protocol::MessageIndex index) {
    const std::uint8_t c = tx_counters_[static_cast<std::size_t>(index)];
    tx_counters_[static_cast<std::size_t>(index)] = protocol::next_counter(c);
    return c;
  }

  hal::LoopbackNode node_;
  std::array<std::uint8_t, protocol::kMessageCount> tx_counters_{};
  protocol::ReceiveCounters counters_;
  protocol::SampleAssembler<double> heartbeat_rx_{protocol::message(protocol::kControllerHeartbeat), 1};
  protocol::SampleAssembler<double> velocity_rx_{protocol::message(protocol::kCameraVelocity), 1};
  protocol::SampleAssembler<double> counters_rx_{protocol::message(protocol::kFaultCounters), 1};
};

}  // namespace vservo::test
