// The controller's bus in lockstep (vs-controller --mode lockstep): simulated time moves
// one control period per tracker image, so the controller must step exactly once per image and
// only when all of that image's frames are in. The tracker ends every image with its
// TrackingStatus frame (after the MomentSample or ObjectPose frames); a ControllerCommand is acted
// on at once. This bus reads the SocketCAN socket into a bounded queue until such a trigger frame
// (with a good CRC: a corrupted or injected frame never makes the simulated world move) arrives;
// the controller's step then drains the queue as it would drain a CAN controller's FIFO.
#pragma once

#include <array>
#include <cstddef>

#include "vservo/hal/can_bus.hpp"
#include "vservo/protocol/step_trigger.hpp"

namespace vservo::linux_port {

using protocol::StepTrigger;
using protocol::trigger_of;

class LockstepBus final : public hal::CanBus {
 public:
  static constexpr std::size_t kCapacity = 1024;

  // Frames come from and go to `socket`; `poll_fd` is the descriptor to wait on (−1: never wait,
  // frames are pushed by the caller, as a replay does).
  LockstepBus(hal::CanBus& socket, int poll_fd) : socket_(&socket), poll_fd_(poll_fd) {}

  // Moves frames from the socket into the queue until a trigger frame arrives (returns its kind)
  // or `timeout_ms` passes with none (returns none). A frame that finds the queue full pushes
  // out the oldest, counted in counters().dropped: a trigger always gets in.
  StepTrigger wait_for_trigger(int timeout_ms);

  // Queues one frame as if it had arrived from the socket; returns its trigger.
  StepTrigger push_frame(const hal::ReceivedFrame& frame);

  std::size_t queued() const { return size_; }

 private:
  hal::SendStatus do_send(const protocol::CanFrame& frame) override { return socket_->send(frame); }
  bool do_receive(hal::ReceivedFrame& out) override;
  // The socket gets the filters too (the kernel then drops what the controller does not want); the
  // base class applies them to pushed frames as well, so a replayed frame passes the same
  // acceptance test as a live one.
  bool do_set_filters(const hal::CanFilter* filters, std::size_t count) override {
    return socket_->set_filters(filters, count);
  }
  hal::BusState do_state() const override { return socket_->state(); }

  StepTrigger take_from_socket();
  hal::CanBus* socket_;
  int poll_fd_;
  std::array<hal::ReceivedFrame, kCapacity> queue_{};
  std::size_t head_ = 0;
  std::size_t size_ = 0;
};

}  // namespace vservo::linux_port
