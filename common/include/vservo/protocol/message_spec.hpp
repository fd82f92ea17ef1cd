// One CAN message of the catalogue: identifier, length, period, who sends it, its signals. A
// multi-frame message (a moment sample needs 15 frames) is one identifier with a multiplexor: each
// frame carries the frame index, the sample's alive counter and its own CRC.
#pragma once

#include <cstdint>

#include "vservo/protocol/signal_spec.hpp"

namespace vservo::protocol {

enum class Node : std::uint8_t { tracker, controller, host, arm };

constexpr const char* to_string(Node node) {
  switch (node) {
    case Node::tracker: return "Tracker";
    case Node::controller: return "Controller";
    case Node::host: return "Host";
    case Node::arm: return "Arm";
  }
  return "Unknown";
}

inline constexpr int kMaxSignalsPerMessage = 34;
inline constexpr int kMaxFramesPerMessage = 16;  // the multiplexor has 4 bits

// Whether a message carries an authenticator frame, and what its MAC binds it to
// (docs/protocol.md, "Authentication").
enum class Authentication : std::uint8_t {
  none,       // telemetry: E2E protection only
  session,    // bound to the controller's session and a fresh counter: commands, settings, measurements
  handshake,  // the session handshake itself: bound to the key only (session 0, no freshness)
};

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
  Authentication authentication;

  constexpr bool multiplexed() const { return frame_count > 1; }
  constexpr bool authenticated() const { return authentication != Authentication::none; }
  // The authenticator is the last frame of an authenticated sample.
  constexpr int authenticator_frame() const { return frame_count - 1; }
};

}  // namespace vservo::protocol
