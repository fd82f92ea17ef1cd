// The CAN controller as the firmware sees it (DESIGN.md, "hal/"): non-blocking send, receive with
// a timestamp, acceptance filters, error state. Public methods are non-virtual and do the checks
// and counting once; backends implement the private do_… hooks (Pigweed's facade pattern).
#pragma once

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
  bool receive(ReceivedFrame& out) {
    if (!do_receive(out)) return false;
    ++counters_.received;
    return true;
  }

  // Replaces the acceptance filters; no filter accepts everything. False (filters unchanged) for
  // more than kMaxCanFilters or when the backend refuses.
  bool set_filters(const CanFilter* filters, std::size_t count) {
    if (count > kMaxCanFilters || (count > 0 && filters == nullptr)) return false;
    return do_set_filters(filters, count);
  }

  BusState state() const { return do_state(); }
  const BusCounters& counters() const { return counters_; }

 protected:
  // For backends: error frames and drops they observe.
  BusCounters& mutable_counters() { return counters_; }

 private:
  virtual SendStatus do_send(const CanFrame& frame) = 0;
  virtual bool do_receive(ReceivedFrame& out) = 0;
  virtual bool do_set_filters(const CanFilter* filters, std::size_t count) = 0;
  virtual BusState do_state() const = 0;

  BusCounters counters_;
};

}  // namespace vservo::hal
