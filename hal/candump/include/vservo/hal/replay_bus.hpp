// A CanBus backend that plays a recorded log back: each frame becomes receivable when the clock
// reaches its recorded time, measured from the first frame (as canplayer does), so a controller fed
// a recording sees the same frames in the same order at the same intervals. Frames sent to it are
// kept, so a test can compare what the controller commanded with the recording.
#pragma once

#include <cstddef>
#include <vector>

#include "vservo/hal/can_bus.hpp"
#include "vservo/hal/clock.hpp"

namespace vservo::hal {

class ReplayBus final : public CanBus {
 public:
  // Replays `frames` (in timestamp order) with the first one due at clock time `start_us`; the
  // acceptance filters apply as on a real bus (CanBus::receive skips what they refuse).
  ReplayBus(std::vector<ReceivedFrame> frames, const Clock& clock, std::uint64_t start_us);

  bool finished() const { return next_ >= frames_.size(); }
  // When the next frame becomes due, on the clock; UINT64_MAX when finished.
  std::uint64_t next_due_us() const;
  const std::vector<CanFrame>& sent() const { return sent_; }

 private:
  SendStatus do_send(const CanFrame& frame) override;
  bool do_receive(ReceivedFrame& out) override;
  BusState do_state() const override { return BusState::error_active; }

  std::vector<ReceivedFrame> frames_;
  const Clock* clock_;
  std::uint64_t start_us_;
  std::uint64_t first_timestamp_us_ = 0;
  std::size_t next_ = 0;
  std::vector<CanFrame> sent_;
};

}  // namespace vservo::hal
