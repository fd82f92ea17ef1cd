// One signal of a CAN message, as a DBC file describes it: where its bits are, how the raw integer
// maps to the physical value (physical = raw · factor + offset, DBC semantics), and the physical
// range a sender may use and a receiver accepts. Fixed point on the wire: every factor is chosen
// so that the quantisation step is far below what the control law notices (docs/protocol.md).
#pragma once

#include <cstdint>

#include "vservo/protocol/catalogue_prose.hpp"

namespace vservo::protocol {

enum class SignalRole : std::uint8_t {
  value,        // carries data
  crc,          // E2E CRC-8 of the frame (e2e_protection.hpp)
  counter,      // E2E 4-bit alive counter, one value per sample
  multiplexor,  // frame index of a multi-frame message (DBC "M")
  freshness,    // authenticator frame: the low bits of the sample's freshness value
  mac,          // authenticator frame: the truncated AES-128-CMAC of the sample
};

inline constexpr int kNotMultiplexed = -1;

struct SignalSpec {
  const char* name;
  std::uint8_t start;   // Intel (little-endian) start bit, DBC "@1"
  std::uint8_t length;  // bits
  bool is_signed;       // two's complement raw value, DBC "-"
  double factor;
  double offset;
  double minimum;  // physical range accepted by receivers
  double maximum;
  const char* unit;
  SignalRole role;
  int mux;  // the multiplexor value of the frame that carries it, or kNotMultiplexed
  const char* comment;
};

// Builders that keep the catalogue readable: one line per signal.
constexpr SignalSpec crc_signal(const char* name) {
  return {name,
          0,
          8,
          false,
          1.0,
          0.0,
          0.0,
          255.0,
          "",
          SignalRole::crc,
          kNotMultiplexed,
          prose("CRC-8 SAE J1850 over the data ID (CAN id, 2 bytes) and data bytes 1..n-1")};
}
constexpr SignalSpec counter_signal(const char* name) {
  return {name,
          8,
          4,
          false,
          1.0,
          0.0,
          0.0,
          15.0,
          "",
          SignalRole::counter,
          kNotMultiplexed,
          prose("alive counter, +1 (mod 16) per sample; all frames of one sample carry the same value")};
}
constexpr SignalSpec multiplexor_signal(const char* name) {
  return {name,
          12,
          4,
          false,
          1.0,
          0.0,
          0.0,
          15.0,
          "",
          SignalRole::multiplexor,
          kNotMultiplexed,
          prose("frame index within the sample")};
}
// The two signals of an authenticated message's last frame, the authenticator
// (sample_authentication.hpp): bytes 2-3 and 4-7.
constexpr SignalSpec freshness_signal(const char* name, int mux) {
  return {name, 16, 16, false, 1.0, 0.0, 0.0, 65535.0, "", SignalRole::freshness, mux,
          prose("low 16 bits of the sample's freshness value (a counter per message and session)")};
}
constexpr SignalSpec mac_signal(const char* name, int mux) {
  return {name,
          32,
          32,
          false,
          1.0,
          0.0,
          0.0,
          4294967295.0,
          "",
          SignalRole::mac,
          mux,
          prose("AES-128-CMAC over id, session, freshness and the sample's frames, first 4 bytes")};
}
// Full-range fixed-point signals: the physical range is everything the raw field can hold.
constexpr double max_unsigned_code(unsigned length) { return static_cast<double>((std::uint64_t{1} << length) - 1U); }
constexpr double max_signed_code(unsigned length) {
  return static_cast<double>((std::uint64_t{1} << (length - 1U)) - 1U);
}

constexpr SignalSpec unsigned_signal(const char* name, std::uint8_t start, std::uint8_t length, double factor,
                                     const char* unit, const char* comment, int mux = kNotMultiplexed) {
  return {name, start,  length, false, factor, 0.0, 0.0, factor * max_unsigned_code(length), unit, SignalRole::value,
          mux,  prose(comment)};
}
constexpr SignalSpec signed_signal(const char* name, std::uint8_t start, std::uint8_t length, double factor,
                                   const char* unit, const char* comment, int mux = kNotMultiplexed) {
  const double limit = factor * max_signed_code(length);
  return {name, start, length, true, factor, 0.0, -limit, limit, unit, SignalRole::value, mux, prose(comment)};
}
// An unsigned signal whose physical range is narrower than its field, e.g. a ratio in [0, 1].
constexpr SignalSpec bounded_signal(const char* name, std::uint8_t start, std::uint8_t length, double factor,
                                    double minimum, double maximum, const char* unit, const char* comment,
                                    int mux = kNotMultiplexed) {
  return {name, start, length, false, factor, 0.0, minimum, maximum, unit, SignalRole::value, mux, prose(comment)};
}
// An enumeration: raw = physical, 0…maximum.
constexpr SignalSpec enum_signal(const char* name, std::uint8_t start, std::uint8_t length, int maximum,
                                 const char* comment, int mux = kNotMultiplexed) {
  return {name, start, length, false, 1.0, 0.0, 0.0, static_cast<double>(maximum), "", SignalRole::value, mux, prose(comment)};
}

}  // namespace vservo::protocol
