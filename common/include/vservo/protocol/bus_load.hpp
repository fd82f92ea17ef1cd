// Worst-case CAN bus load of the catalogue (docs/protocol.md, "Bus load"). A classic standard
// frame with n data bytes has 47 + 8n bits nominal (SOF to intermission); bit stuffing can insert
// one bit after every four equal bits of the 34 + 8n bits from SOF to the end of the CRC, so at
// most ⌊(34 + 8n − 1)/4⌋ more: 111 and 135 bits for n = 8 (docs/protocol.md, "Bus load").
#pragma once

#include <cstdint>

#include "vservo/protocol/message_catalogue.hpp"

namespace vservo::protocol {

constexpr unsigned nominal_frame_bits(unsigned data_bytes) { return 47U + 8U * data_bytes; }
constexpr unsigned worst_case_frame_bits(unsigned data_bytes) {
  return nominal_frame_bits(data_bytes) + (34U + 8U * data_bytes - 1U) / 4U;
}
static_assert(nominal_frame_bits(8) == 111 && worst_case_frame_bits(8) == 135, "docs/protocol.md, Bus load");

// The messages with the control period are sent once per control step — the measurement of the
// active mode, the commanded velocity; the other periodic messages are sent at the first step
// their period has passed, so at most once a step (the joint telemetry: every step up to 50 Hz),
// and on-event messages (commands, set-points) are not part of the steady load. The joint
// positions come either from the controller (its arm measures them) or from an arm node on the
// bus (the controller's arm is bus-only), never from both: one of the two is counted.
constexpr bool sent_in_mode(MessageIndex index, ServoMode mode) {
  if (index == kMomentSample) return mode == ServoMode::moments;
  if (index == kObjectPose) return mode == ServoMode::pose;
  return index != kArmJointPosition;  // in place of JointPosition, the same size and period
}

constexpr double samples_per_second(const MessageSpec& m, double rate_hz) {
  if (m.period_ms == kControlPeriodMs) return rate_hz;
  const double own_rate = 1000.0 / m.period_ms;
  return own_rate < rate_hz ? own_rate : rate_hz;
}

// Worst-case bits per second of steady traffic in `mode` at `rate_hz` control steps per second.
constexpr double worst_case_bits_per_second(ServoMode mode, double rate_hz) {
  double bits = 0.0;
  for (int k = 0; k < kMessageCount; ++k) {
    const MessageSpec& m = kMessages[k];
    if (m.period_ms == 0 || !sent_in_mode(static_cast<MessageIndex>(k), mode)) continue;
    const double frame_bits = static_cast<double>(worst_case_frame_bits(m.length)) * m.frame_count;
    bits += frame_bits * samples_per_second(m, rate_hz);
  }
  return bits;
}

constexpr double worst_case_bus_load(ServoMode mode, double rate_hz, double bitrate = 1e6) {
  return worst_case_bits_per_second(mode, rate_hz) / bitrate;
}

}  // namespace vservo::protocol
