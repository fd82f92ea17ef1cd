// An in-memory CAN bus with several nodes, for tests and the simulation: a frame sent by one node
// reaches every other node whose filters accept it, in send order, timestamped by the bus's clock.
// Fixed capacity, no heap, so it could run on the target too. A FrameInjector seen by every frame
// lets tests drop or corrupt frame N (STYLE.md, failure-injecting fakes).
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>

#include "vservo/hal/can_bus.hpp"
#include "vservo/hal/clock.hpp"

namespace vservo::hal {

// Sees every frame on the wire; returns false to drop it (it may also modify it).
class FrameInjector {
 public:
  virtual ~FrameInjector() = default;
  virtual bool on_frame(CanFrame& frame) = 0;
};

class LoopbackNode;

class LoopbackBus {
 public:
  static constexpr std::size_t kMaxNodes = 8;

  explicit LoopbackBus(const Clock& clock) : clock_(&clock) {}
  LoopbackBus(const LoopbackBus&) = delete;
  LoopbackBus& operator=(const LoopbackBus&) = delete;
  ~LoopbackBus() = default;

  void set_injector(FrameInjector* injector) { injector_ = injector; }
  std::uint32_t frames_on_wire() const { return frames_on_wire_; }

 private:
  friend class LoopbackNode;
  bool attach(LoopbackNode* node);
  void detach(const LoopbackNode* node);
  void transmit(const LoopbackNode* sender, const CanFrame& frame);

  const Clock* clock_;
  std::array<LoopbackNode*, kMaxNodes> nodes_{};
  FrameInjector* injector_ = nullptr;
  std::uint32_t frames_on_wire_ = 0;
};

class LoopbackNode final : public CanBus {
 public:
  static constexpr std::size_t kQueueDepth = 256;

  // Attaches itself to the bus; attached() is false when the bus already has kMaxNodes nodes.
  explicit LoopbackNode(LoopbackBus& bus) : bus_(&bus), attached_(bus.attach(this)) {}
  ~LoopbackNode() override { bus_->detach(this); }
  // The bus holds its address: not copyable, not movable.
  LoopbackNode(const LoopbackNode&) = delete;
  LoopbackNode& operator=(const LoopbackNode&) = delete;

  bool attached() const { return attached_; }
  // Test hooks: fault confinement as a real controller would report it; every send answered with
  // `status` (nothing transmitted) until it is ok again, as a full transmit queue does.
  void set_state(BusState state) { state_ = state; }
  void set_send_status(SendStatus status) { send_status_ = status; }
  std::size_t pending() const { return count_; }

 private:
  friend class LoopbackBus;

  SendStatus do_send(const CanFrame& frame) override {
    if (!attached_) return SendStatus::io_error;
    if (send_status_ != SendStatus::ok) return send_status_;
    bus_->transmit(this, frame);
    return SendStatus::ok;
  }

  bool do_receive(ReceivedFrame& out) override {
    if (count_ == 0) return false;
    out = queue_[head_];
    head_ = (head_ + 1) % kQueueDepth;
    --count_;
    return true;
  }

  BusState do_state() const override { return state_; }

  // As a controller's hardware filter: a refused frame takes no place in the queue.
  void deliver(const CanFrame& frame, std::uint64_t timestamp_us) {
    if (!accepts(frame.id)) return;
    if (count_ == kQueueDepth) {
      ++mutable_counters().dropped;
      return;
    }
    queue_[(head_ + count_) % kQueueDepth] = ReceivedFrame{frame, timestamp_us};
    ++count_;
  }

  LoopbackBus* bus_;
  bool attached_ = false;
  BusState state_ = BusState::error_active;
  SendStatus send_status_ = SendStatus::ok;
  std::array<ReceivedFrame, kQueueDepth> queue_{};
  std::size_t head_ = 0;
  std::size_t count_ = 0;
};

inline bool LoopbackBus::attach(LoopbackNode* node) {
  auto* const free_slot = std::find(nodes_.begin(), nodes_.end(), nullptr);
  if (free_slot == nodes_.end()) return false;
  *free_slot = node;
  return true;
}

inline void LoopbackBus::detach(const LoopbackNode* node) {
  std::replace_if(nodes_.begin(), nodes_.end(), [node](const LoopbackNode* slot) { return slot == node; }, nullptr);
}

inline void LoopbackBus::transmit(const LoopbackNode* sender, const CanFrame& frame) {
  CanFrame on_wire = frame;
  if (injector_ != nullptr && !injector_->on_frame(on_wire)) return;
  ++frames_on_wire_;
  const std::uint64_t now = clock_->now_us();
  for (LoopbackNode* node : nodes_) {
    if (node != nullptr && node != sender) node->deliver(on_wire, now);
  }
}

}  // namespace vservo::hal
