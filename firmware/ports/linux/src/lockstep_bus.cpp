#include "vservo/ports/linux/lockstep_bus.hpp"

#include <poll.h>

#include <chrono>

namespace vservo::linux_port {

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
