// CRC-8 SAE J1850 (polynomial 0x1D, initial value 0xFF, final XOR 0xFF), the CRC of AUTOSAR's
// E2E Profile 1 and of Crc_CalculateCRC8. Check value: CRC of the ASCII "123456789" is 0x4B.
// Table-driven (256 bytes, built at compile time): the bitwise loop cost ~0.2 µs a frame, a third of
// a 15-frame moment sample's decoding on the host (docs/benchmarks.md).
#pragma once

#include <cstddef>
#include <cstdint>

namespace vservo::protocol {

inline constexpr std::uint8_t kCrc8Polynomial = 0x1D;
inline constexpr std::uint8_t kCrc8Initial = 0xFF;
inline constexpr std::uint8_t kCrc8FinalXor = 0xFF;

// The register after shifting the byte `value` through it bit by bit (MSB first).
constexpr std::uint8_t crc8_shift_byte(std::uint8_t value) {
  for (int bit = 0; bit < 8; ++bit) {
    const bool top = (value & 0x80U) != 0;
    value = static_cast<std::uint8_t>(value << 1U);
    if (top) value = static_cast<std::uint8_t>(value ^ kCrc8Polynomial);
  }
  return value;
}

struct Crc8Table {
  std::uint8_t entry[256] = {};
  constexpr Crc8Table() {
    for (unsigned k = 0; k < 256; ++k) entry[k] = crc8_shift_byte(static_cast<std::uint8_t>(k));
  }
};
inline constexpr Crc8Table kCrc8Table{};

// Continues a CRC over more bytes; `state` is the running register (before the final XOR).
constexpr std::uint8_t crc8_update(std::uint8_t state, const std::uint8_t* bytes, std::size_t count) {
  for (std::size_t k = 0; k < count; ++k) state = kCrc8Table.entry[static_cast<std::uint8_t>(state ^ bytes[k])];
  return state;
}

constexpr std::uint8_t crc8(const std::uint8_t* bytes, std::size_t count) {
  return static_cast<std::uint8_t>(crc8_update(kCrc8Initial, bytes, count) ^ kCrc8FinalXor);
}

}  // namespace vservo::protocol
