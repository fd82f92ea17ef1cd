// The frames a host puts on the bus for one sample of a message the controller receives, built by
// the host's encoder from signal values. The controller fuzzer builds every encoded frame here and
// nowhere else: when the protocol adds to what a sample travels as (another frame, an
// authenticator), this function is the one to change.
#pragma once

#include <cstdint>

#include "vservo/protocol/message_frames.hpp"
#include "vservo/protocol/message_spec.hpp"

namespace vservo::fuzz {

// status is not ok (and no frame is given) when a value is outside its signal's range.
inline protocol::EncodedSample host_frames(const protocol::MessageSpec& message,
                                           const protocol::SignalValues<double>& values, std::uint8_t counter) {
  return protocol::encode_sample(message, values, counter);
}

}  // namespace vservo::fuzz
