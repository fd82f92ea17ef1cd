// SLCAN, the Lawicel CANUSB ASCII protocol (Lawicel "CAN232/CANUSB" manual; Linux
// drivers/net/can/slcan, can-utils slcand): one command per line, terminated by CR.
//   tIIIL<data>   standard data frame: 3 hex digits of identifier, 1 of length (0–8), 2 per byte
//   TIIIIIIIIL…   extended (29-bit) data frame        rIIIL / RIIIIIIIIL  remote frames
//   O  open the channel    C  close it    Sn  bit rate n (0 = 10 kbit/s … 8 = 1 Mbit/s)
//   V  version             F  status flags
// The device answers CR on success and BEL on error; `t` is acknowledged by "z\r".
// Hex digits are accepted in either case and written upper-case, as slcand writes them.
// vservo's protocol uses standard data frames only (can_frame.hpp): extended and remote frames are
// recognised and refused, never silently misread. The codec lives in vservo::hal with the rest of
// this include folder; its names say slcan.
#pragma once

#include <cstddef>
#include <cstdint>

#include "vservo/protocol/can_frame.hpp"

namespace vservo::hal {

using protocol::CanFrame;

inline constexpr std::size_t kSlcanMaxLineLength = 1 + 8 + 1 + 16;  // "T", 29-bit id, length, 8 bytes
inline constexpr char kSlcanEnd = '\r';
inline constexpr char kSlcanError = '\a';

enum class SlcanLineKind : std::uint8_t {
  data_frame,      // t: `frame` holds it
  open,            // O
  close,           // C
  bitrate,         // Sn: `bitrate_code` holds n
  version,         // V
  status_flags,    // F
  extended_frame,  // T: well formed, but not a frame vservo's protocol carries
  remote_frame,    // r, R: idem
  invalid,         // anything else, or a malformed command
};

struct SlcanLine {
  SlcanLineKind kind = SlcanLineKind::invalid;
  CanFrame frame{};
  std::uint8_t bitrate_code = 0;
};

constexpr int slcan_hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

constexpr char slcan_hex_digit(unsigned value) { return "0123456789ABCDEF"[value & 0xFU]; }

// Parses `count` hex digits at `text` into `out`; false on any non-hex digit.
constexpr bool parse_slcan_hex(const char* text, std::size_t count, std::uint32_t& out) {
  out = 0;
  for (std::size_t k = 0; k < count; ++k) {
    const int v = slcan_hex_value(text[k]);
    if (v < 0) return false;
    out = (out << 4) | static_cast<std::uint32_t>(v);
  }
  return true;
}

// Checks a frame line's identifier, length digit and data digits (`id_digits` 3 or 8); fills
// `frame` for a standard frame. The line is the text between the command letter and the CR.
constexpr bool parse_slcan_frame_fields(const char* text, std::size_t length, std::size_t id_digits, bool remote,
                                        CanFrame& frame) {
  if (length < id_digits + 1) return false;
  std::uint32_t id = 0;
  std::uint32_t dlc = 0;
  if (!parse_slcan_hex(text, id_digits, id) || !parse_slcan_hex(text + id_digits, 1, dlc)) return false;
  if (id > (id_digits == 3 ? 0x7FFU : 0x1FFFFFFFU) || dlc > protocol::kMaxClassicLength) return false;
  const std::size_t data_digits = remote ? 0 : 2 * dlc;
  if (length != id_digits + 1 + data_digits) return false;
  frame = CanFrame{};
  frame.id = static_cast<std::uint16_t>(id & 0x7FFU);
  frame.length = static_cast<std::uint8_t>(dlc);
  for (std::uint32_t k = 0; k < data_digits / 2; ++k) {
    std::uint32_t byte = 0;
    if (!parse_slcan_hex(text + id_digits + 1 + std::size_t{2} * k, 2, byte)) return false;
    frame.data[k] = static_cast<std::uint8_t>(byte);
  }
  return true;
}

// One line, without its CR.
constexpr SlcanLine parse_slcan_line(const char* text, std::size_t length) {
  SlcanLine line;
  if (length == 0) return line;
  const char* rest = text + 1;
  const std::size_t n = length - 1;
  CanFrame frame{};
  switch (text[0]) {
    case 't':
      if (parse_slcan_frame_fields(rest, n, 3, false, frame)) {
        line.kind = SlcanLineKind::data_frame;
        line.frame = frame;
      }
      return line;
    case 'T':
      if (parse_slcan_frame_fields(rest, n, 8, false, frame)) line.kind = SlcanLineKind::extended_frame;
      return line;
    case 'r':
      if (parse_slcan_frame_fields(rest, n, 3, true, frame)) line.kind = SlcanLineKind::remote_frame;
      return line;
    case 'R':
      if (parse_slcan_frame_fields(rest, n, 8, true, frame)) line.kind = SlcanLineKind::remote_frame;
      return line;
    case 'O': line.kind = n == 0 ? SlcanLineKind::open : SlcanLineKind::invalid; return line;
    case 'C': line.kind = n == 0 ? SlcanLineKind::close : SlcanLineKind::invalid; return line;
    case 'V': line.kind = n == 0 ? SlcanLineKind::version : SlcanLineKind::invalid; return line;
    case 'F': line.kind = n == 0 ? SlcanLineKind::status_flags : SlcanLineKind::invalid; return line;
    case 'S':
      if (n == 1 && rest[0] >= '0' && rest[0] <= '8') {
        line.kind = SlcanLineKind::bitrate;
        line.bitrate_code = static_cast<std::uint8_t>(rest[0] - '0');
      }
      return line;
    default: return line;
  }
}

// "tIIIL<data>\r" for a standard data frame; returns the number of characters written (at most
// kMaxLineLength + 1). The frame must be valid (id ≤ 0x7FF, length ≤ 8: CanBus::send checks).
constexpr std::size_t encode_slcan_frame(const CanFrame& frame, char* out) {
  std::size_t n = 0;
  out[n++] = 't';
  out[n++] = slcan_hex_digit(static_cast<unsigned>(frame.id) >> 8);
  out[n++] = slcan_hex_digit(static_cast<unsigned>(frame.id) >> 4);
  out[n++] = slcan_hex_digit(frame.id);
  out[n++] = slcan_hex_digit(frame.length);
  for (std::uint8_t k = 0; k < frame.length && k < protocol::kMaxClassicLength; ++k) {
    out[n++] = slcan_hex_digit(static_cast<unsigned>(frame.data[k]) >> 4);
    out[n++] = slcan_hex_digit(frame.data[k]);
  }
  out[n++] = kSlcanEnd;
  return n;
}

// Collects characters into lines. A line longer than any SLCAN command is marked overlong and
// parses as invalid once its CR arrives (the stream resynchronises on CR). LF is ignored, so that
// "\r\n"-terminated input from a terminal works too.
class SlcanLineAssembler {
 public:
  // True when `c` completed a line (then text()/length() hold it until the next push).
  constexpr bool push(char c) {
    if (complete_) {
      length_ = 0;
      overlong_ = false;
      complete_ = false;
    }
    if (c == '\n') return false;
    if (c == kSlcanEnd) {
      complete_ = true;
      return true;
    }
    if (length_ < kSlcanMaxLineLength) {
      text_[length_++] = c;
    } else {
      overlong_ = true;
    }
    return false;
  }
  constexpr SlcanLine line() const { return overlong_ ? SlcanLine{} : parse_slcan_line(text_, length_); }

 private:
  char text_[kSlcanMaxLineLength] = {};
  std::size_t length_ = 0;
  bool overlong_ = false;
  bool complete_ = false;
};

}  // namespace vservo::hal
