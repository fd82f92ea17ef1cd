#include "vservo/ports/linux/lockstep_bus.hpp"

#include <poll.h>

#include <chrono>

#include "vservo/protocol/bit_field.hpp"
#include "vservo/protocol/e2e_protection.hpp"
#include "vservo/protocol/message_catalogue.hpp"
#include "vservo/protocol/stop_frame.hpp"

namespace vservo::linux_port {

namespace {

// The frame index of a frame of a multiplexed message (catalogue convention: signal 2).
std::uint64_t frame_index(const protocol::MessageSpec& message, const protocol::CanFrame& frame) {
  const protocol::SignalSpec& index = message.signals[2];
  return protocol::read_bits(frame.data, index.start, index.length);
}

bool completes(protocol::MessageIndex message, const protocol::CanFrame& frame) {
  const protocol::MessageSpec& spec = protocol::message(message);
  return frame.id == spec.id && frame_index(spec, frame) == static_cast<std::uint64_t>(spec.authenticator_frame());
}

}  // namespace

// A sample's last frame (its authenticator) completes it, so that the step sees it whole; a stop
// steps at its first frame too, since the controller honours that frame alone.
StepTrigger trigger_of(const protocol::CanFrame& frame) {
  if (!protocol::frame_crc_ok(frame)) return StepTrigger::none;
  if (completes(protocol::kTrackingStatus, frame)) return StepTrigger::measurement;
  if (completes(protocol::kControllerCommand, frame) || completes(protocol::kSessionRequest, frame) ||
      protocol::is_stop_frame(frame)) {
    return StepTrigger::command;
  }
  return StepTrigger::none;
}

StepTrigger LockstepBus::wait_for_trigger(int timeout_ms) {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point deadline = Clock::now() + std::chrono::milliseconds(timeout_ms);
  for (;;) {
    const StepTrigger trigger = take_from_socket();
    if (trigger != StepTrigger::none) return trigger;
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    if (left <= 0 || poll_fd_ < 0) return StepTrigger::none;
    pollfd fd{poll_fd_, POLLIN, 0};
    // EINTR (a stop signal) returns to the caller's loop through the deadline check.
    if (::poll(&fd, 1, static_cast<int>(left)) < 0) return StepTrigger::none;
  }
}

StepTrigger LockstepBus::take_from_socket() {
  hal::ReceivedFrame frame;
  while (socket_->receive(frame)) {
    const StepTrigger trigger = push_frame(frame);
    if (trigger != StepTrigger::none) return trigger;
  }
  return StepTrigger::none;
}

StepTrigger LockstepBus::push_frame(const hal::ReceivedFrame& frame) {
  if (!accepts(frame.frame.id)) return StepTrigger::none;
  // Full: the oldest frame gives way. Dropping the newest instead would drop the trigger too, and
  // with no step to drain the queue every later frame, for ever.
  if (size_ == kCapacity) {
    ++mutable_counters().dropped;
    head_ = (head_ + 1) % kCapacity;
    --size_;
  }
  // Lockstep time is simulated: the socket's real-time stamp means nothing to the controller, whose
  // watchdog then counts from the step that drains the frame.
  queue_[(head_ + size_) % kCapacity] = hal::ReceivedFrame{frame.frame, 0};
  ++size_;
  return trigger_of(frame.frame);
}

bool LockstepBus::do_receive(hal::ReceivedFrame& out) {
  if (size_ == 0) return false;
  out = queue_[head_];
  head_ = (head_ + 1) % kCapacity;
  --size_;
  return true;
}

}  // namespace vservo::linux_port
