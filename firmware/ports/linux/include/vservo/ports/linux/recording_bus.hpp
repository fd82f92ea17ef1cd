// A bus with nothing on it that keeps every frame sent to it: the controller's bus when it replays
// a capture (vs-controller --replay), so that what it sends can be compared with what the live
// controller sent.
#pragma once

#include <vector>

#include "vservo/hal/can_bus.hpp"

namespace vservo::linux_port {

class RecordingBus final : public hal::CanBus {
 public:
  const std::vector<protocol::CanFrame>& sent() const { return sent_; }

 private:
  hal::SendStatus do_send(const protocol::CanFrame& frame) override {
    sent_.push_back(frame);
    return hal::SendStatus::ok;
  }
  bool do_receive(hal::ReceivedFrame& /*out*/) override { return false; }
  hal::BusState do_state() const override { return hal::BusState::error_active; }

  std::vector<protocol::CanFrame> sent_;
};

}  // namespace vservo::linux_port
