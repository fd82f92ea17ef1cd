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
  while (!finished() && next_due_us() <= clock_->now_us()) {
    const ReceivedFrame& recorded = frames_[next_];
    out = ReceivedFrame{recorded.frame, next_due_us()};
    ++next_;
    bool accepted = filters_.empty();
    for (const CanFilter& f : filters_) accepted = accepted || f.accepts(out.frame.id);
    if (accepted) return true;
  }
  return false;
}

bool ReplayBus::do_set_filters(const CanFilter* filters, std::size_t count) {
  filters_.assign(filters, filters + count);
  return true;
}

}  // namespace vservo::hal
