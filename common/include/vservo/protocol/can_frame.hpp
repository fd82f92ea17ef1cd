// One classic CAN data frame as the protocol sees it: an 11-bit identifier and up to 8 data bytes.
// Every vservo message fits this (docs/protocol.md); CAN FD is a transport option of the SocketCAN
// backend, never a requirement of the protocol.
#pragma once

#include <array>
#include <cstdint>

namespace vservo::protocol {

inline constexpr std::uint16_t kMaxStandardId = 0x7FF;
inline constexpr std::uint8_t kMaxClassicLength = 8;

struct CanFrame {
  std::uint16_t id = 0;     // 11-bit standard identifier
  std::uint8_t length = 0;  // data length code, 0…8
  std::array<std::uint8_t, kMaxClassicLength> data{};
};

static_assert(sizeof(CanFrame) == 12, "a frame is 2 + 1 + 8 bytes (plus one of padding)");

inline bool operator==(const CanFrame& a, const CanFrame& b) {
  if (a.id != b.id || a.length != b.length) return false;
  for (std::uint8_t k = 0; k < a.length && k < kMaxClassicLength; ++k) {
    if (a.data[k] != b.data[k]) return false;
  }
  return true;
}
inline bool operator!=(const CanFrame& a, const CanFrame& b) { return !(a == b); }

}  // namespace vservo::protocol
