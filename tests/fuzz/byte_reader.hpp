// The fuzzers' view of their input as a sequence of small decisions, read front to back (unlike
// libFuzzer's FuzzedDataProvider, which takes integers from the end) so that a seed can be written
// by hand or by a script: one byte per choice, little-endian integers. Past the end every read
// gives zero, so any input is a complete sequence.
#pragma once

#include <cstddef>
#include <cstdint>

namespace vservo::fuzz {

class ByteReader {
 public:
  ByteReader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

  bool empty() const { return position_ >= size_; }
  std::size_t remaining() const { return empty() ? 0 : size_ - position_; }

  std::uint8_t byte() { return empty() ? std::uint8_t{0} : data_[position_++]; }
  std::uint16_t u16() { return static_cast<std::uint16_t>(byte() | (unsigned{byte()} << 8U)); }
  std::uint32_t u32() { return u16() | (std::uint32_t{u16()} << 16U); }
  std::uint64_t u64() { return u32() | (std::uint64_t{u32()} << 32U); }
  // One byte read as a choice among `count` (1…256) alternatives.
  unsigned choice(unsigned count) { return byte() % count; }
  bool flag() { return (byte() & 1U) != 0; }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t position_ = 0;
};

}  // namespace vservo::fuzz
