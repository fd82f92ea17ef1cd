// A CanBus for a controller stepping in lockstep on a bus that delivers frames as they come (the
// Cortex-M lockstep image over SLCAN): frames are moved from the underlying bus into a bounded
// queue until one that ends a period or must be acted on arrives (protocol/step_trigger.hpp); the
// controller's step then drains the queue as it would a CAN controller's FIFO, and the frames
// behind the trigger stay in the underlying bus for the next step. So the controller steps
// exactly once per tracker image, with all of that image's frames, however the serial line
// happens to split them in time.
//
// Firmware-safe: a fixed array, no heap, bounded loops (each call moves at most what has
// arrived). A frame that finds the queue full pushes out the oldest, counted in
// counters().dropped: dropping the newest would drop the trigger too, and with no step to drain
// the queue every later frame, for ever.
#pragma once

#include <array>
#include <cstddef>

#include "vservo/hal/can_bus.hpp"
#include "vservo/protocol/step_trigger.hpp"

namespace vservo::hal {

template <std::size_t Capacity>
class LockstepQueueBus final : public CanBus {
  static_assert(Capacity > 0, "a lockstep queue holds at least the trigger");

 public:
  explicit LockstepQueueBus(CanBus& inner) : inner_(&inner) {}

  // Moves frames from the underlying bus into the queue until a trigger arrives (returns its
  // kind) or the underlying bus has nothing more (returns none); never blocks.
  protocol::StepTrigger take_until_trigger() {
    ReceivedFrame frame;
    while (inner_->receive(frame)) {
      if (!accepts(frame.frame.id)) continue;
      push(frame);
      const protocol::StepTrigger trigger = protocol::trigger_of(frame.frame);
      if (trigger != protocol::StepTrigger::none) return trigger;
    }
    return protocol::StepTrigger::none;
  }

  std::size_t queued() const { return size_; }

 private:
  void push(const ReceivedFrame& frame) {
    if (size_ == Capacity) {
      ++mutable_counters().dropped;
      head_ = (head_ + 1) % Capacity;
      --size_;
    }
    // Lockstep time is simulated: the line's real-time stamp means nothing to the controller,
    // whose watchdog then counts from the step that drains the frame (as vs-controller's
    // LockstepBus does).
    queue_[(head_ + size_) % Capacity] = ReceivedFrame{frame.frame, 0};
    ++size_;
  }

  SendStatus do_send(const CanFrame& frame) override { return inner_->send(frame); }

  bool do_receive(ReceivedFrame& out) override {
    if (size_ == 0) return false;
    out = queue_[head_];
    head_ = (head_ + 1) % Capacity;
    --size_;
    return true;
  }

  // The underlying bus gets the filters too, so that it skips unwanted frames itself.
  bool do_set_filters(const CanFilter* filters, std::size_t count) override {
    return inner_->set_filters(filters, count);
  }

  BusState do_state() const override { return inner_->state(); }

  CanBus* inner_;
  std::array<ReceivedFrame, Capacity> queue_{};
  std::size_t head_ = 0;
  std::size_t size_ = 0;
};

}  // namespace vservo::hal
