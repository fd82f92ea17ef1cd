// All frames of one sample of a message, encoded from its signal values.
#pragma once

#include <array>
#include <cstdint>

#include "vservo/protocol/frame_codec.hpp"

namespace vservo::protocol {

struct EncodedSample {
  FrameStatus status = FrameStatus::ok;
  std::uint8_t frame_count = 0;
  std::array<CanFrame, kMaxFramesPerMessage> frames{};
};

template <typename S>
EncodedSample encode_sample(const MessageSpec& message, const SignalValues<S>& values, std::uint8_t counter) {
  EncodedSample out;
  for (int k = 0; k < message.frame_count; ++k) {
    out.status = encode_frame(message, k, values, counter, out.frames[static_cast<std::size_t>(k)]);
    if (out.status != FrameStatus::ok) return out;
  }
  out.frame_count = message.frame_count;
  return out;
}

}  // namespace vservo::protocol
