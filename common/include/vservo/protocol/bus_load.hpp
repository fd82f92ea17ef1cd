// Worst-case CAN bus load of the catalogue (docs/protocol.md, "Bus load"). A classic standard
// frame with n data bytes has 47 + 8n bits nominal (SOF to intermission); bit stuffing can insert
// one bit after every four equal bits of the 34 + 8n bits from SOF to the end of the CRC, so at
// most ⌊(34 + 8n − 1)/4⌋ more: 111 and 135 bits for n = 8 (DESIGN.md, "CAN").
#pragma once

#include <cstdint>

#include "vservo/protocol/message_catalogue.hpp"

namespace vservo::protocol {

constexpr unsigned nominal_frame_bits(unsigned data_bytes) { return 47U + 8U * data_bytes; }
constexpr unsigned worst_case_frame_bits(unsigned data_bytes) {
  return nominal_frame_bits(data_bytes) + (34U + 8U * data_bytes - 1U) / 4U;
}
static_assert(nominal_frame_bits(8) == 111 && worst_case_frame_bits(8) == 135, "DESIGN.md, CAN");

// Messages sent once per control step in each mode; the others keep their own periods, and
// on-event messages (commands, set-points) are not part of the steady load.
constexpr bool sent_every_step(MessageIndex index, ServoMode mode) {
  switch (index) {
    case kMomentSample: return mode == ServoMode::moments;
    case kObjectPose: return mode == ServoMode::pose;
    case kCameraVelocity:
    case kJointPosition: return true;
    default: return false;
  }
}

// Worst-case bits per second of steady traffic in `mode` at `rate_hz` control steps per second.
constexpr double worst_case_bits_per_second(ServoMode mode, double rate_hz) {
  double bits = 0.0;
  for (int k = 0; k < kMessageCount; ++k) {
    const auto index = static_cast<MessageIndex>(k);
    const MessageSpec& m = kMessages[k];
    const double frame_bits = static_cast<double>(worst_case_frame_bits(m.length)) * m.frame_count;
    if (sent_every_step(index, mode)) {
      bits += frame_bits * rate_hz;
    } else if (m.period_ms > 0 && index != kMomentSample && index != kObjectPose && index != kCameraVelocity &&
               index != kJointPosition) {
      bits += frame_bits * 1000.0 / m.period_ms;
    }
  }
  return bits;
}

constexpr double worst_case_bus_load(ServoMode mode, double rate_hz, double bitrate = 1e6) {
  return worst_case_bits_per_second(mode, rate_hz) / bitrate;
}

}  // namespace vservo::protocol
