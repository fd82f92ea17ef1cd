#include "vservo/arm_node/arm_node.hpp"

#include "vservo/protocol/frame_codec.hpp"
#include "vservo/protocol/message_catalogue.hpp"
#include "vservo/protocol/message_frames.hpp"
#include "vservo/protocol/stop_frame.hpp"

namespace vservo::arm_node {

namespace {

using protocol::SignalValues;

// Any counter step: a node that joins finds the streams anywhere in their count, and freshness —
// not the alive counter — is what refuses a replay.
constexpr std::uint8_t kAnyCounterStep = protocol::kCounterModulus - 1U;

std::uint32_t halves(const SignalValues<double>& v, int low, int high) {
  return static_cast<std::uint32_t>(v[static_cast<std::size_t>(low)]) |
         (static_cast<std::uint32_t>(v[static_cast<std::size_t>(high)]) << 16U);
}

hal::CameraTwist twist_of(const SignalValues<double>& v) {
  hal::CameraTwist twist;
  for (int k = 0; k < 6; ++k) twist(k) = static_cast<float>(v[static_cast<std::size_t>(protocol::kVx + k)]);
  return twist;
}

}  // namespace

ArmNode::ArmNode(hal::CanBus& bus, hal::SimulatedArm& arm, hal::RandomSource& random, const ArmNodeConfig& config)
    : bus_(&bus),
      arm_(&arm),
      random_(&random),
      config_(config),
      channel_(config.key),
      velocity_rx_(protocol::message(protocol::kCameraVelocity), kAnyCounterStep, &channel_),
      session_rx_(protocol::message(protocol::kSessionAnnounce), kAnyCounterStep, &channel_),
      join_rx_(protocol::message(protocol::kArmJoinAnnounce), kAnyCounterStep, &channel_) {}

void ArmNode::step(std::uint64_t now_us) {
  if (!started_) {
    started_ = true;
    last_step_us_ = now_us;
    last_command_us_ = now_us;
  }
  hal::ReceivedFrame received;
  while (bus_->receive(received)) route(received.frame, now_us);
  if (config_.lockstep_period_s <= 0.0) {
    arm_->advance(static_cast<double>(now_us - last_step_us_) * 1e-6);
    if (now_us >= next_telemetry_us_) {
      next_telemetry_us_ = now_us + config_.telemetry_period_us;
      publish_joints();
    }
  }
  last_step_us_ = now_us;
  // Free-running, the controller sends a velocity every step, idle or not: silence means it is
  // gone. In lockstep it sends one per tracker image, however slowly they come.
  const bool free_running = config_.lockstep_period_s <= 0.0;
  if (free_running && joined_ && now_us - last_command_us_ > config_.rejoin_after_us) rejoin_now_ = true;
  if (rejoin_now_) {
    joined_ = false;
    join_asked_ = false;
    rejoin_now_ = false;
  }
  if (!joined_ && (!join_asked_ || now_us >= next_join_us_)) ask_to_join(now_us);
}

void ArmNode::route(const protocol::CanFrame& frame, std::uint64_t now_us) {
  using protocol::id_of;
  using protocol::SampleEvent;
  if (protocol::is_stop_frame(frame)) {
    arm_->emergency_stop();
    protocol::count(counters_.stops);
    return;
  }
  switch (frame.id) {
    case id_of(protocol::kCameraVelocity):
      // Before it joined, the node has no session to check a sample in: not counted.
      if (joined_ && velocity_rx_.accept(frame, counters_.rx) == SampleEvent::complete) on_velocity(now_us);
      return;
    case id_of(protocol::kSessionAnnounce):
      if (session_rx_.accept(frame, counters_.rx) == SampleEvent::complete) on_session_announce(now_us);
      return;
    case id_of(protocol::kArmJoinAnnounce):
      if (join_rx_.accept(frame, counters_.rx) == SampleEvent::complete) on_join_announce(now_us);
      return;
    default: return;  // the acceptance filters of a real node would not have let it in
  }
}

void ArmNode::on_velocity(std::uint64_t now_us) {
  protocol::count(counters_.commands);
  last_command_us_ = now_us;
  const hal::CameraTwist twist = twist_of(velocity_rx_.values());
  if (!arm_->enabled()) {
    // Enabled again only at rest: a controller that commands motion to an arm it did not see stop
    // (its own watchdog, a stop) must come to rest first, through its own stop and enable.
    if (!twist.isZero(0.0F)) {
      protocol::count(counters_.refused_while_stopped);
      return;
    }
    arm_->enable();
  }
  if (arm_->command_camera_velocity(twist) != hal::ArmStatus::ok) protocol::count(counters_.arm_refusals);
  if (config_.lockstep_period_s > 0.0) {
    arm_->advance(config_.lockstep_period_s);
    publish_joints();
  }
}

void ArmNode::on_session_announce(std::uint64_t /*now_us*/) {
  const SignalValues<double>& v = session_rx_.values();
  const std::uint32_t announced = halves(v, protocol::kAnnounceSessionLow, protocol::kAnnounceSessionHigh);
  // Authentic but not fresh (a handshake message): a replayed announcement can only make the node
  // ask again, which the controller answers with its present session.
  if (joined_ && announced != channel_.session()) rejoin_now_ = true;
}

void ArmNode::on_join_announce(std::uint64_t now_us) {
  const SignalValues<double>& v = join_rx_.values();
  const std::uint32_t echoed = halves(v, protocol::kJoinEchoedNonceLow, protocol::kJoinEchoedNonceHigh);
  if (!join_asked_ || joined_ || echoed != join_nonce_) return;  // another node's answer, or an old one
  channel_.set_session(halves(v, protocol::kJoinSessionLow, protocol::kJoinSessionHigh));
  velocity_rx_.join_session(halves(v, protocol::kJoinVelocityFreshnessLow, protocol::kJoinVelocityFreshnessHigh));
  joined_ = true;
  last_command_us_ = now_us;
  protocol::count(counters_.joins);
}

void ArmNode::ask_to_join(std::uint64_t now_us) {
  join_nonce_ = 0;
  while (join_nonce_ == 0) join_nonce_ = random_->random_u32();
  SignalValues<double> v{};
  v[protocol::kJoinRequestNonceLow] = static_cast<double>(join_nonce_ & 0xFFFFU);
  v[protocol::kJoinRequestNonceHigh] = static_cast<double>(join_nonce_ >> 16U);
  send(protocol::kArmJoinRequest, v, join_counter_);
  join_asked_ = true;
  next_join_us_ = now_us + config_.join_retry_us;
  protocol::count(counters_.join_requests);
}

void ArmNode::publish_joints() {
  SignalValues<double> v{};
  const vservo::hal::Vector6d& q = arm_->joint_positions();
  for (int k = 0; k < 6; ++k) v[static_cast<std::size_t>(protocol::kArmQ1 + k)] = q(k);
  send(protocol::kArmJointPosition, v, joints_counter_);
}

bool ArmNode::send(protocol::MessageIndex index, const SignalValues<double>& values, std::uint8_t& counter) {
  const protocol::MessageSpec& spec = protocol::message(index);
  protocol::EncodedSample sample = protocol::encode_sample(spec, values, counter);
  counter = protocol::next_counter(counter);
  if (sample.status != protocol::FrameStatus::ok) return false;
  if (spec.authenticated()) protocol::authenticate(spec, sample.frames.data(), channel_, handshake_freshness_++);
  bool sent = true;
  for (std::uint8_t k = 0; k < sample.frame_count; ++k) {
    sent = bus_->send(sample.frames[k]) == hal::SendStatus::ok && sent;
  }
  return sent;
}

}  // namespace vservo::arm_node
