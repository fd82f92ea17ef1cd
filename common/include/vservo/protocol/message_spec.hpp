// One CAN message of the catalogue: identifier, length, period, who sends it, its signals. A
// multi-frame message (a moment sample needs 15 frames) is one identifier with a multiplexor: each
// frame carries the frame index, the sample's alive counter and its own CRC.
#pragma once

#include <cstdint>

#include "vservo/protocol/signal_spec.hpp"

namespace vservo::protocol {

enum class Node : std::uint8_t { tracker, controller, host };

constexpr const char* to_string(Node node) {
  switch (node) {
    case Node::tracker: return "Tracker";
    case Node::controller: return "Controller";
    case Node::host: return "Host";
  }
  return "Unknown";
}

inline constexpr int kMaxSignalsPerMessage = 32;
inline constexpr int kMaxFramesPerMessage = 16;  // the multiplexor has 4 bits

struct MessageSpec {
  const char* name;
  std::uint16_t id;
  std::uint8_t length;      // data bytes of every frame of the message
  std::uint16_t period_ms;  // 0: sent on event (commands, set-points)
  Node sender;
  Node receiver;
  std::uint8_t frame_count;  // 1, or the number of multiplexed frames of one sample
  const SignalSpec* signals;
  std::uint8_t signal_count;
  const char* comment;

  constexpr bool multiplexed() const { return frame_count > 1; }
};

}  // namespace vservo::protocol
