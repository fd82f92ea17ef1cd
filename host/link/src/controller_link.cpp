#include "vservo/host/controller_link.hpp"

#include <algorithm>

#include "vservo/protocol/frame_codec.hpp"
#include "vservo/protocol/moment_codec.hpp"
#include "vservo/protocol/pose_codec.hpp"
#include "vservo/protocol/stop_frame.hpp"

namespace vservo {

using protocol::MessageIndex;
using protocol::SignalValues;

namespace {

// Telemetry is received with the largest counter step the protocol allows, so that a lost sample
// is counted but never blocks the next one (docs/protocol.md, E2E).
constexpr std::uint8_t kTelemetryCounterDelta = 14;

Eigen::Matrix<double, 6, 1> six_values(const SignalValues<double>& values, int first) {
  Eigen::Matrix<double, 6, 1> out;
  for (int k = 0; k < 6; ++k) out(k) = values[static_cast<std::size_t>(first + k)];
  return out;
}

}  // namespace

const char* describe(const LinkStatus& status) {
  if (status.no_session) return "no session with the controller (it has not announced the one asked for)";
  if (status.encoding != protocol::FrameStatus::ok) return protocol::to_string(status.encoding);
  return hal::to_string(status.bus);
}

const char* to_string(SessionState state) {
  switch (state) {
    case SessionState::none: return "none";
    case SessionState::requested: return "requested";
    case SessionState::established: return "established";
    case SessionState::lost: return "lost";
  }
  return "unknown";
}

ControllerLink::ControllerLink(hal::CanBus& bus, const protocol::AesKey& key)
    : bus_(&bus),
      channel_(key),
      heartbeat_rx_(protocol::message(protocol::kControllerHeartbeat), kTelemetryCounterDelta),
      velocity_rx_(protocol::message(protocol::kCameraVelocity), kTelemetryCounterDelta, &channel_),
      joint_position_rx_(protocol::message(protocol::kJointPosition), kTelemetryCounterDelta),
      arm_joint_position_rx_(protocol::message(protocol::kArmJointPosition), kTelemetryCounterDelta),
      joint_velocity_rx_(protocol::message(protocol::kJointVelocity), kTelemetryCounterDelta),
      counters_rx_(protocol::message(protocol::kFaultCounters), kTelemetryCounterDelta),
      announce_rx_(protocol::message(protocol::kSessionAnnounce), kTelemetryCounterDelta, &channel_) {}

LinkStatus ControllerLink::open_session(std::uint32_t nonce) {
  requested_nonce_ = nonce;
  session_state_ = SessionState::requested;
  SignalValues<double> v{};
  v[protocol::kRequestNonceLow] = static_cast<double>(nonce & 0xFFFFU);
  v[protocol::kRequestNonceHigh] = static_cast<double>(nonce >> 16U);
  return send(protocol::kSessionRequest, v);
}

void ControllerLink::on_announce(const SignalValues<double>& v) {
  const auto half = [&](int k) { return static_cast<std::uint32_t>(v[static_cast<std::size_t>(k)]); };
  const std::uint32_t session = half(protocol::kAnnounceSessionLow) | (half(protocol::kAnnounceSessionHigh) << 16U);
  const std::uint32_t nonce = half(protocol::kAnnounceNonceLow) | (half(protocol::kAnnounceNonceHigh) << 16U);
  if (session_state_ == SessionState::requested && nonce == requested_nonce_) {
    channel_.set_session(session);
    tx_freshness_.fill(0);
    velocity_rx_.start_session();
    session_state_ = SessionState::established;
  } else if (session_state_ == SessionState::established && session != channel_.session()) {
    session_state_ = SessionState::lost;
  }
}

std::uint8_t ControllerLink::next_counter(MessageIndex index) {
  std::uint8_t& counter = tx_counters_[static_cast<std::size_t>(index)];
  const std::uint8_t current = counter;
  counter = protocol::next_counter(current);
  return current;
}

LinkStatus ControllerLink::send_frames(MessageIndex index, protocol::EncodedSample sample) {
  LinkStatus status;
  status.encoding = sample.status;
  if (sample.status != protocol::FrameStatus::ok) return status;
  const protocol::MessageSpec& spec = protocol::message(index);
  if (spec.authentication == protocol::Authentication::session) {
    // A stop needs no session: the controller honours its first frame unauthenticated.
    if (session_state_ != SessionState::established && !protocol::is_stop_frame(sample.frames[0])) {
      status.no_session = true;
      return status;
    }
    protocol::authenticate(spec, sample.frames.data(), channel_, tx_freshness_[static_cast<std::size_t>(index)]++);
  } else if (spec.authentication == protocol::Authentication::handshake) {
    protocol::authenticate(spec, sample.frames.data(), channel_, 0);
  }
  for (int f = 0; f < sample.frame_count; ++f) {
    status.bus = bus_->send(sample.frames[static_cast<std::size_t>(f)]);
    if (status.bus != hal::SendStatus::ok) break;
  }
  return status;
}

LinkStatus ControllerLink::send(MessageIndex index, const SignalValues<double>& values) {
  return send_frames(index, protocol::encode_sample(protocol::message(index), values, next_counter(index)));
}

LinkStatus ControllerLink::command(protocol::CommandCode code) {
  SignalValues<double> v{};
  v[protocol::kCommandCode] = static_cast<double>(code);
  return send(protocol::kControllerCommand, v);
}

LinkStatus ControllerLink::select(const MomentServoSelection& selection) {
  SignalValues<double> v{};
  v[protocol::kSelectServoMode] = static_cast<double>(selection.mode);
  v[protocol::kSelectSymmetry] = selection.centro_symmetric ? 1.0 : 0.0;
  v[protocol::kSelectInteraction] = selection.interaction_model;
  v[protocol::kSelectFirstInvariant] = selection.first_invariant;
  v[protocol::kSelectSecondInvariant] = selection.second_invariant;
  v[protocol::kSelectFeedForward] = selection.feed_forward ? 1.0 : 0.0;
  v[protocol::kSelectMomentLaw] = selection.plane_pose_law ? 1.0 : 0.0;
  return send(protocol::kSelectMode, v);
}

LinkStatus ControllerLink::set_gain(double at_zero, double at_infinity, double slope_at_zero) {
  SignalValues<double> v{};
  v[protocol::kGainZero] = at_zero;
  v[protocol::kGainInfinity] = at_infinity;
  v[protocol::kGainSlope] = slope_at_zero;
  return send(protocol::kSetGain, v);
}

LinkStatus ControllerLink::set_limits(double max_linear_speed, double max_angular_speed, double max_condition_number) {
  SignalValues<double> v{};
  v[protocol::kMaxLinearSpeed] = max_linear_speed;
  v[protocol::kMaxAngularSpeed] = max_angular_speed;
  v[protocol::kMaxCondition] = max_condition_number;
  return send(protocol::kSetLimits, v);
}

LinkStatus ControllerLink::set_target(const TargetSettings& target) {
  SignalValues<double> v{};
  v[protocol::kTargetDepth] = target.desired_depth;
  v[protocol::kTargetThreshold] = target.convergence_threshold;
  v[protocol::kTargetSteps] = target.convergence_steps;
  v[protocol::kTargetWatchdog] = target.watchdog_periods;
  return send(protocol::kSetTarget, v);
}

LinkStatus ControllerLink::desired_moments(const MomentSet<double>& moments) {
  const MessageIndex index = protocol::kDesiredMoments;
  return send_frames(index, protocol::encode_moments(protocol::message(index), moments, next_counter(index)));
}

LinkStatus ControllerLink::moments(const MomentSet<double>& moments) {
  const MessageIndex index = protocol::kMomentSample;
  return send_frames(index, protocol::encode_moments(protocol::message(index), moments, next_counter(index)));
}

namespace {
protocol::PoseSample<double> pose_sample(const Pose<double>& cMo) {
  protocol::PoseSample<double> p;
  p.translation = cMo.translation();
  p.theta_u = theta_u(Eigen::Matrix3d(cMo.linear()));
  return p;
}
}  // namespace

LinkStatus ControllerLink::desired_pose(const Pose<double>& cdMo) {
  const MessageIndex index = protocol::kDesiredPose;
  return send_frames(index, protocol::encode_pose(protocol::message(index), pose_sample(cdMo), next_counter(index)));
}

LinkStatus ControllerLink::pose(const Pose<double>& cMo, double inlier_ratio, double residual_px, int sites) {
  protocol::PoseSample<double> p = pose_sample(cMo);
  p.inlier_ratio = inlier_ratio;
  p.residual_px = residual_px;
  p.sites = sites;
  const MessageIndex index = protocol::kObjectPose;
  return send_frames(index, protocol::encode_pose(protocol::message(index), p, next_counter(index)));
}

LinkStatus ControllerLink::tracking(protocol::TrackingState state, int images, double time_ms) {
  SignalValues<double> v{};
  v[protocol::kTrackingState] = static_cast<double>(state);
  // Both are information for the operator, never a reason to drop the status: the image count
  // wraps with its 16-bit field (a run of more than 65535 images) and a processing time beyond
  // the field (655.35 ms, a stalled machine) is sent as its maximum.
  const protocol::MessageSpec& spec = protocol::message(protocol::kTrackingStatus);
  v[protocol::kTrackingImages] = static_cast<double>(images < 0 ? 0 : images % 65536);
  v[protocol::kTrackingTime] = std::clamp(time_ms, 0.0, spec.signals[protocol::kTrackingTime].maximum);
  return send(protocol::kTrackingStatus, v);
}

int ControllerLink::poll() {
  int completed = 0;
  hal::ReceivedFrame received;
  while (bus_->receive(received)) {
    if (route(received.frame)) ++completed;
  }
  return completed;
}

bool ControllerLink::route(const protocol::CanFrame& frame) {
  using protocol::id_of;
  using protocol::SampleEvent;
  ControllerTelemetry& t = telemetry_;
  const auto complete = [&](protocol::SampleAssembler<double>& rx) {
    return rx.accept(frame, rx_counters_) == SampleEvent::complete;
  };
  switch (frame.id) {
    case id_of(protocol::kControllerHeartbeat): {
      if (!complete(heartbeat_rx_)) return false;
      const SignalValues<double>& v = heartbeat_rx_.values();
      t.state = static_cast<protocol::SupervisorState>(v[protocol::kHeartbeatState]);
      t.mode = static_cast<protocol::ServoMode>(v[protocol::kHeartbeatMode]);
      t.fault = static_cast<protocol::FaultCode>(v[protocol::kHeartbeatFault]);
      t.step_count = static_cast<int>(v[protocol::kHeartbeatSteps]);
      t.error_norm = v[protocol::kHeartbeatErrorNorm];
      ++t.heartbeats;
      return true;
    }
    case id_of(protocol::kCameraVelocity):
      // Checked with the key once in the session: before, the controller's samples are of a
      // session the host does not know yet, and are dropped uncounted.
      if (session_state_ != SessionState::established) return false;
      if (!complete(velocity_rx_)) return false;
      t.camera_velocity = six_values(velocity_rx_.values(), protocol::kVx);
      ++t.velocities;
      return true;
    case id_of(protocol::kJointPosition):
      if (!complete(joint_position_rx_)) return false;
      t.joint_position = six_values(joint_position_rx_.values(), protocol::kQ1);
      ++t.joint_positions;
      return true;
    case id_of(protocol::kArmJointPosition):
      // The joints of an arm node on the bus: the controller publishes none for a bus-only arm.
      if (!complete(arm_joint_position_rx_)) return false;
      t.joint_position = six_values(arm_joint_position_rx_.values(), protocol::kArmQ1);
      ++t.joint_positions;
      return true;
    case id_of(protocol::kJointVelocity):
      if (!complete(joint_velocity_rx_)) return false;
      t.joint_velocity = six_values(joint_velocity_rx_.values(), protocol::kQd1);
      ++t.joint_velocities;
      return true;
    case id_of(protocol::kFaultCounters): {
      if (!complete(counters_rx_)) return false;
      const SignalValues<double>& v = counters_rx_.values();
      t.crc_errors = v[protocol::kCrcErrors];
      t.counter_repeats = v[protocol::kCounterRepeats];
      t.counter_jumps = v[protocol::kCounterJumps];
      t.partial_samples = v[protocol::kPartialSamples];
      t.range_errors = v[protocol::kRangeErrors];
      t.stale_measurements = v[protocol::kStaleMeasurements];
      t.bus_errors = v[protocol::kBusErrors];
      t.authentication_failures = v[protocol::kAuthenticationFailures];
      t.sessions_started = v[protocol::kSessionsStarted];
      t.standstill_violations = v[protocol::kStandstillViolations];
      ++t.counter_reports;
      return true;
    }
    case id_of(protocol::kSessionAnnounce):
      if (!complete(announce_rx_)) return false;
      on_announce(announce_rx_.values());
      return true;
    default: return false;  // the host's own frames echoed back, other nodes' traffic
  }
}

}  // namespace vservo
