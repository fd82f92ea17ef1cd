// End-to-end protection in the style of AUTOSAR E2E Profile 1: each frame carries a CRC-8 (SAE
// J1850) computed over the data ID — here the CAN identifier, low byte then high byte — and all
// data bytes but the CRC byte itself; and a 4-bit alive counter that the sender increments once per
// sample. Protecting the identifier means a frame delivered under the wrong identifier fails too.
#pragma once

#include <cstdint>

#include "vservo/protocol/can_frame.hpp"
#include "vservo/protocol/crc8.hpp"

namespace vservo::protocol {

inline constexpr std::uint8_t kCounterModulus = 16;

constexpr std::uint8_t frame_crc(const CanFrame& frame) {
  const std::uint8_t data_id[2] = {static_cast<std::uint8_t>(frame.id & 0xFFU),
                                   static_cast<std::uint8_t>(frame.id >> 8U)};
  std::uint8_t state = crc8_update(kCrc8Initial, data_id, 2);
  if (frame.length > 1) state = crc8_update(state, frame.data.data() + 1, frame.length - 1U);
  return static_cast<std::uint8_t>(state ^ kCrc8FinalXor);
}

// Stamps the CRC into byte 0; call last, after every other byte is written.
constexpr void protect_frame(CanFrame& frame) { frame.data[0] = frame_crc(frame); }

constexpr bool frame_crc_ok(const CanFrame& frame) { return frame.length >= 2 && frame.data[0] == frame_crc(frame); }

constexpr std::uint8_t next_counter(std::uint8_t counter) {
  return static_cast<std::uint8_t>((counter + 1U) % kCounterModulus);
}

// The receiver's verdict on a sample's alive counter (AUTOSAR E2E_P01 check statuses).
enum class CounterCheck : std::uint8_t {
  initial,         // first sample seen: accepted, becomes the reference
  ok,              // counter advanced by one
  ok_some_lost,    // advanced by 2 … max_delta: accepted, the samples in between were lost
  repeated,        // same counter as the last accepted sample: rejected
  wrong_sequence,  // advanced by more than max_delta: rejected, and the receiver re-synchronises on it
};

// The alive-counter state of one receiver. max_delta is AUTOSAR's MaxDeltaCounter (1 = no loss
// tolerated).
class AliveCounterMonitor {
 public:
  explicit constexpr AliveCounterMonitor(std::uint8_t max_delta = 2) : max_delta_(max_delta) {}

  constexpr CounterCheck check(std::uint8_t counter) {
    counter = static_cast<std::uint8_t>(counter % kCounterModulus);
    if (!has_last_) {
      has_last_ = true;
      last_ = counter;
      return CounterCheck::initial;
    }
    const auto delta = static_cast<std::uint8_t>((counter + kCounterModulus - last_) % kCounterModulus);
    last_ = counter;
    if (delta == 0) return CounterCheck::repeated;
    if (delta == 1) return CounterCheck::ok;
    if (delta <= max_delta_) return CounterCheck::ok_some_lost;
    return CounterCheck::wrong_sequence;
  }

  // Forget the reference, e.g. after a watchdog expiry: the next sample is `initial` again.
  constexpr void reset() { has_last_ = false; }

 private:
  std::uint8_t max_delta_;
  std::uint8_t last_ = 0;
  bool has_last_ = false;
};

}  // namespace vservo::protocol
