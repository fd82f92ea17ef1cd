// CRC-8 SAE J1850 (polynomial 0x1D, initial value 0xFF, final XOR 0xFF), the CRC of AUTOSAR's
// E2E Profile 1 and of Crc_CalculateCRC8. Check value: CRC of the ASCII "123456789" is 0x4B.
// Bitwise rather than table-driven: 8 bytes a frame cost ~64 shifts, and the table would be 256
// bytes of flash on the target for no measurable gain at 100 Hz.
#pragma once

#include <cstddef>
#include <cstdint>

namespace vservo::protocol {

inline constexpr std::uint8_t kCrc8Polynomial = 0x1D;
inline constexpr std::uint8_t kCrc8Initial = 0xFF;
inline constexpr std::uint8_t kCrc8FinalXor = 0xFF;

// Continues a CRC over more bytes; `state` is the running register (before the final XOR).
constexpr std::uint8_t crc8_update(std::uint8_t state, const std::uint8_t* bytes, std::size_t count) {
  for (std::size_t k = 0; k < count; ++k) {
    state = static_cast<std::uint8_t>(state ^ bytes[k]);
    for (int bit = 0; bit < 8; ++bit) {
      const bool top = (state & 0x80U) != 0;
      state = static_cast<std::uint8_t>(state << 1U);
      if (top) state = static_cast<std::uint8_t>(state ^ kCrc8Polynomial);
    }
  }
  return state;
}

constexpr std::uint8_t crc8(const std::uint8_t* bytes, std::size_t count) {
  return static_cast<std::uint8_t>(crc8_update(kCrc8Initial, bytes, count) ^ kCrc8FinalXor);
}

}  // namespace vservo::protocol
