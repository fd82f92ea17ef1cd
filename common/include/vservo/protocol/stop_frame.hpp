// The one frame honoured without authentication (docs/safety.md): the first frame of a
// ControllerCommand sample with code stop, its length and CRC right. The controller acts on it, the
// lockstep bus steps on it, the host sends it outside any session — all by this one test.
#pragma once

#include <cstdint>

#include "vservo/protocol/bit_field.hpp"
#include "vservo/protocol/e2e_protection.hpp"
#include "vservo/protocol/message_catalogue.hpp"

namespace vservo::protocol {

constexpr bool is_stop_frame(const CanFrame& frame) {
  const MessageSpec& command = message(kControllerCommand);
  if (frame.id != command.id || frame.length != command.length || !frame_crc_ok(frame)) return false;
  const SignalSpec& index = command.signals[kCommandFrame];
  const SignalSpec& code = command.signals[kCommandCode];
  return read_bits(frame.data, index.start, index.length) == 0U &&
         read_bits(frame.data, code.start, code.length) == static_cast<std::uint64_t>(CommandCode::stop);
}

}  // namespace vservo::protocol
