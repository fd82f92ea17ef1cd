// Reading and writing an unsigned bit field of a CAN payload in Intel (little-endian) order, the
// DBC byte order "@1": bit b of the field is payload bit start + b, and payload bit n is bit n % 8
// of byte n / 8. This is the only bit-level code of the protocol.
#pragma once

#include <array>
#include <cstdint>

#include "vservo/protocol/can_frame.hpp"

namespace vservo::protocol {

using Payload = std::array<std::uint8_t, kMaxClassicLength>;

// The payload as one little-endian 64-bit word: payload bit n is word bit n.
constexpr std::uint64_t payload_word(const Payload& payload) {
  std::uint64_t word = 0;
  for (unsigned k = 0; k < kMaxClassicLength; ++k) word |= static_cast<std::uint64_t>(payload[k]) << (8U * k);
  return word;
}

constexpr void store_payload_word(Payload& payload, std::uint64_t word) {
  for (unsigned k = 0; k < kMaxClassicLength; ++k) payload[k] = static_cast<std::uint8_t>(word >> (8U * k));
}

constexpr std::uint64_t low_bits_mask(unsigned length) {
  return length >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << length) - 1U;
}

constexpr std::uint64_t read_bits(std::uint64_t word, unsigned start, unsigned length) {
  return (word >> start) & low_bits_mask(length);
}

constexpr std::uint64_t read_bits(const Payload& payload, unsigned start, unsigned length) {
  return read_bits(payload_word(payload), start, length);
}

// Writes the low `length` bits of `value` into the word; the other bits are left as they are.
constexpr std::uint64_t write_bits(std::uint64_t word, unsigned start, unsigned length, std::uint64_t value) {
  const std::uint64_t mask = low_bits_mask(length) << start;
  return (word & ~mask) | ((value << start) & mask);
}

constexpr void write_bits(Payload& payload, unsigned start, unsigned length, std::uint64_t value) {
  store_payload_word(payload, write_bits(payload_word(payload), start, length, value));
}

}  // namespace vservo::protocol
