// The CAN controller as the firmware sees it (hal/README.md): non-blocking send, receive with a
// timestamp, acceptance filters, error state. Public methods are non-virtual and do the checks,
// the filtering and the counting once; backends implement the private do_… hooks (Pigweed's
// facade pattern).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "vservo/protocol/can_frame.hpp"

namespace vservo::hal {

using protocol::CanFrame;

struct ReceivedFrame {
  CanFrame frame;
  std::uint64_t timestamp_us = 0;  // when the frame was received, on the backend's monotonic clock
};

// Accepts a frame when (frame.id & mask) == (id & mask), as SocketCAN's can_filter does.
struct CanFilter {
  std::uint16_t id = 0;
  std::uint16_t mask = 0;
  constexpr bool accepts(std::uint16_t frame_id) const { return (frame_id & mask) == (id & mask); }
};

inline constexpr std::size_t kMaxCanFilters = 16;

// ISO 11898-1 fault confinement states.
enum class BusState : std::uint8_t { error_active, error_passive, bus_off };

enum class SendStatus : std::uint8_t {
  ok,
  invalid_frame,  // identifier beyond 11 bits or length beyond 8
  queue_full,     // transmit queue full: try again next step
  bus_off,        // the controller is bus-off: nothing can be sent
  io_error,       // the backend failed (errno on Linux)
};

constexpr const char* to_string(SendStatus status) {
  switch (status) {
    case SendStatus::ok: return "ok";
    case SendStatus::invalid_frame: return "invalid frame";
    case SendStatus::queue_full: return "transmit queue full";
    case SendStatus::bus_off: return "bus-off";
    case SendStatus::io_error: return "I/O error";
  }
  return "unknown";
}

struct BusCounters {
  std::uint32_t sent = 0;
  std::uint32_t send_failures = 0;
  std::uint32_t received = 0;
  std::uint32_t error_frames = 0;  // error frames reported by the controller
  std::uint32_t dropped = 0;       // receive queue overruns and frames the protocol cannot carry
};

class CanBus {
 public:
  virtual ~CanBus() = default;
  CanBus() = default;
  CanBus(const CanBus&) = delete;
  CanBus& operator=(const CanBus&) = delete;

  SendStatus send(const CanFrame& frame) {
    SendStatus status = SendStatus::invalid_frame;
    if (frame.id <= protocol::kMaxStandardId && frame.length <= protocol::kMaxClassicLength) {
      status = state() == BusState::bus_off ? SendStatus::bus_off : do_send(frame);
    }
    if (status == SendStatus::ok) {
      ++counters_.sent;
    } else {
      ++counters_.send_failures;
    }
    return status;
  }

  // The oldest pending frame that passed the filters; false when there is none (never blocks).
  // A frame the filters refuse is never returned, even one a backend had taken before the filters
  // changed or one a kernel delivered from before its filter was set: it is skipped.
  bool receive(ReceivedFrame& out) {
    ReceivedFrame pending;
    while (do_receive(pending)) {
      if (!accepts(pending.frame.id)) continue;
      out = pending;
      ++counters_.received;
      return true;
    }
    return false;
  }

  // Replaces the acceptance filters; no filter accepts everything. False (filters unchanged) for
  // more than kMaxCanFilters or when the backend refuses.
  bool set_filters(const CanFilter* filters, std::size_t count) {
    if (count > kMaxCanFilters || (count > 0 && filters == nullptr)) return false;
    // The backend first, so that its refusal leaves the filters in force unchanged.
    if (!do_set_filters(filters, count)) return false;
    for (std::size_t k = 0; k < count; ++k) filters_[k] = filters[k];
    filter_count_ = count;
    return true;
  }

  // Whether the filters in force accept a frame with this identifier. Backends that queue frames
  // call it before queuing, so that an unwanted frame takes no queue space (as with a hardware
  // filter); receive() applies it to every frame it returns.
  bool accepts(std::uint16_t id) const {
    if (filter_count_ == 0) return true;
    for (std::size_t k = 0; k < filter_count_; ++k) {
      if (filters_[k].accepts(id)) return true;
    }
    return false;
  }

  BusState state() const { return do_state(); }
  const BusCounters& counters() const { return counters_; }

 protected:
  // For backends: error frames and drops they observe.
  BusCounters& mutable_counters() { return counters_; }

 private:
  virtual SendStatus do_send(const CanFrame& frame) = 0;
  virtual bool do_receive(ReceivedFrame& out) = 0;
  // Programs the filters into the hardware or the kernel (SocketCAN's CAN_RAW_FILTER) where there
  // is one; false when it refuses them. The base class keeps and applies them in any case.
  virtual bool do_set_filters(const CanFilter* /*filters*/, std::size_t /*count*/) { return true; }
  virtual BusState do_state() const = 0;

  BusCounters counters_;
  std::array<CanFilter, kMaxCanFilters> filters_{};
  std::size_t filter_count_ = 0;
};

}  // namespace vservo::hal
