#include "vservo/hal/replay_bus.hpp"

#include <cstdint>
#include <utility>

namespace vservo::hal {

ReplayBus::ReplayBus(std::vector<ReceivedFrame> frames, const Clock& clock, std::uint64_t start_us)
    : frames_(std::move(frames)), clock_(&clock), start_us_(start_us) {
  if (!frames_.empty()) first_timestamp_us_ = frames_.front().timestamp_us;
}

std::uint64_t ReplayBus::next_due_us() const {
  if (finished()) return UINT64_MAX;
  return start_us_ + (frames_[next_].timestamp_us - first_timestamp_us_);
}

SendStatus ReplayBus::do_send(const CanFrame& frame) {
  sent_.push_back(frame);
  return SendStatus::ok;
}

bool ReplayBus::do_receive(ReceivedFrame& out) {
  if (finished() || next_due_us() > clock_->now_us()) return false;
  out = ReceivedFrame{frames_[next_].frame, next_due_us()};
  ++next_;
  return true;
}

}  // namespace vservo::hal
