// CanBus over an SLCAN serial line (slcan_codec.hpp): the device end of a Lawicel adapter, so
// that a host attaches it with `slcand` (or any SLCAN tool) as if it were a USB-CAN adapter. The
// host's `t` lines are the frames this node receives; the frames it sends go out as `t` lines.
// O/C/Sn/V/F are answered as an adapter answers them. Frames arrive and leave only while the
// channel is open (after O); a send on a closed channel is an I/O error.
//
// No transmit or receive queue beyond the serial port's own: receive() parses as many bytes as it
// takes to find the next accepted frame, so a step drains what has arrived.
#pragma once

#include <cstring>

#include "vservo/hal/can_bus.hpp"
#include "vservo/hal/clock.hpp"
#include "vservo/hal/serial_port.hpp"
#include "vservo/hal/slcan_codec.hpp"

namespace vservo::hal {

struct SlcanCounters {
  std::uint32_t commands = 0;       // O, C, S, V, F lines answered
  std::uint32_t refused_lines = 0;  // invalid, extended or remote lines, frames while closed (BEL sent)
  std::uint32_t filtered = 0;       // valid frames the acceptance filters rejected
};

class SlcanBus final : public CanBus {
 public:
  // Firmware version and status flags reported to V and F.
  static constexpr const char* kVersionReply = "V1013\r";
  static constexpr const char* kStatusReply = "F00\r";

  SlcanBus(SerialPort& port, const Clock& clock) : port_(&port), clock_(&clock) {}

  bool is_open() const { return open_; }
  std::uint8_t bitrate_code() const { return bitrate_code_; }
  const SlcanCounters& slcan_counters() const { return slcan_; }

 private:
  SendStatus do_send(const CanFrame& frame) override {
    if (!open_) return SendStatus::io_error;
    char line[kSlcanMaxLineLength + 1];
    const std::size_t n = encode_slcan_frame(frame, line);
    return write(line, n) ? SendStatus::ok : SendStatus::io_error;
  }

  bool do_receive(ReceivedFrame& out) override {
    std::uint8_t byte = 0;
    while (port_->read(byte)) {
      if (!assembler_.push(static_cast<char>(byte))) continue;
      if (handle(assembler_.line(), out)) return true;
    }
    return false;
  }

  BusState do_state() const override { return BusState::error_active; }

  // True when the line was a frame for this node (then in `out`).
  bool handle(const SlcanLine& line, ReceivedFrame& out) {
    switch (line.kind) {
      case SlcanLineKind::data_frame:
        if (!open_) return refuse();
        write("z\r");
        if (!accepts(line.frame.id)) {
          ++slcan_.filtered;
          return false;
        }
        out.frame = line.frame;
        out.timestamp_us = clock_->now_us();
        return true;
      case SlcanLineKind::open: return answer(!open_, [this] { open_ = true; });
      case SlcanLineKind::close: return answer(open_, [this] { open_ = false; });
      case SlcanLineKind::bitrate: return answer(!open_, [this, &line] { bitrate_code_ = line.bitrate_code; });
      case SlcanLineKind::version: return reply(kVersionReply);
      case SlcanLineKind::status_flags: return reply(kStatusReply);
      case SlcanLineKind::extended_frame:
      case SlcanLineKind::remote_frame: ++mutable_counters().dropped; return refuse();
      case SlcanLineKind::invalid: return refuse();
    }
    return refuse();
  }

  // A command allowed only in one channel state (O when closed, C when open, S when closed).
  template <typename Apply>
  bool answer(bool allowed, Apply apply) {
    if (!allowed) return refuse();
    apply();
    ++slcan_.commands;
    write("\r");
    return false;
  }
  bool reply(const char* text) {
    ++slcan_.commands;
    write(text);
    return false;
  }
  bool refuse() {
    ++slcan_.refused_lines;
    write("\a");
    return false;
  }
  bool write(const char* text) { return write(text, std::strlen(text)); }
  bool write(const char* text, std::size_t n) {
    for (std::size_t k = 0; k < n; ++k) {  // byte by byte: a char is not a uint8_t to the type system
      const auto byte = static_cast<std::uint8_t>(text[k]);
      if (!port_->write(&byte, 1)) return false;
    }
    return true;
  }

  SerialPort* port_;
  const Clock* clock_;
  SlcanLineAssembler assembler_;
  bool open_ = false;
  std::uint8_t bitrate_code_ = 6;  // 500 kbit/s, the protocol's nominal rate
  SlcanCounters slcan_;
};

}  // namespace vservo::hal
