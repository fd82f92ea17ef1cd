// Reading and writing an unsigned bit field of a CAN payload in Intel (little-endian) order, the
// DBC byte order "@1": bit b of the field is payload bit start + b, and payload bit n is bit n % 8
// of byte n / 8. This is the only bit-level code of the protocol.
#pragma once

#include <array>
#include <cstdint>

#include "vservo/protocol/can_frame.hpp"

namespace vservo::protocol {

using Payload = std::array<std::uint8_t, kMaxClassicLength>;

// Whether [start, start + length) lies inside an 8-byte payload and fits 64 bits.
constexpr bool bit_field_fits(unsigned start, unsigned length) {
  return length >= 1 && length <= 64 && start + length <= 8U * kMaxClassicLength;
}

constexpr std::uint64_t read_bits(const Payload& payload, unsigned start, unsigned length) {
  std::uint64_t value = 0;
  for (unsigned b = 0; b < length; ++b) {
    const unsigned n = start + b;
    const std::uint64_t bit = (payload[n / 8U] >> (n % 8U)) & 1U;
    value |= bit << b;
  }
  return value;
}

// Writes the low `length` bits of `value`; the other payload bits are left as they are.
constexpr void write_bits(Payload& payload, unsigned start, unsigned length, std::uint64_t value) {
  for (unsigned b = 0; b < length; ++b) {
    const unsigned n = start + b;
    const auto mask = static_cast<std::uint8_t>(1U << (n % 8U));
    if ((value >> b) & 1U) {
      payload[n / 8U] = static_cast<std::uint8_t>(payload[n / 8U] | mask);
    } else {
      payload[n / 8U] = static_cast<std::uint8_t>(payload[n / 8U] & ~mask);
    }
  }
}

}  // namespace vservo::protocol
