// A signed integer of up to 126 bits of magnitude, exact or marked invalid: what the fixed-point
// core needs to evaluate a polynomial in 32-bit raw values exactly (a degree-4 monomial of Q20
// values is a Q80 integer of up to 4 · 31 bits). Sign and magnitude, the magnitude in two 64-bit
// words, every operation by 32-bit partial products so that a 32-bit core needs no 128-bit type.
// An operation whose result does not fit makes the value invalid, and so does every operation on
// an invalid value: errors as values, never undefined behaviour.
#pragma once

#include <cstdint>

namespace vservo::fixed {

class WideInteger {
 public:
  constexpr WideInteger() noexcept = default;
  constexpr explicit WideInteger(std::int64_t value) noexcept
      : top_(value < 0 ? kNegative : 0U),
        lo_(value < 0 ? 0U - static_cast<std::uint64_t>(value) : static_cast<std::uint64_t>(value)) {}

  static constexpr WideInteger invalid() noexcept {
    WideInteger w;
    w.top_ = kInvalid;
    return w;
  }

  constexpr bool valid() const noexcept { return (top_ & kInvalid) == 0; }
  constexpr bool negative() const noexcept { return (top_ & kNegative) != 0 && !is_zero(); }
  constexpr bool is_zero() const noexcept { return high() == 0 && lo_ == 0; }

  // The magnitude's two words, most significant first.
  constexpr std::uint64_t magnitude_high() const noexcept { return high(); }
  constexpr std::uint64_t magnitude_low() const noexcept { return lo_; }

  // The number of bits of the magnitude (0 for zero).
  constexpr int bit_length() const noexcept {
    int bits = 0;
    for (std::uint64_t w = high(); w != 0; w >>= 1U) ++bits;
    if (bits > 0) return bits + 64;
    for (std::uint64_t w = lo_; w != 0; w >>= 1U) ++bits;
    return bits;
  }

  // value · 2^-shift rounded to nearest (half away from zero), for a result that fits 63 bits;
  // invalid values and results that do not fit give 0 with `fits` false.
  constexpr std::int64_t shifted_right_rounded(int shift, bool& fits) const noexcept {
    fits = false;
    if (!valid() || shift < 0 || shift > 126) return 0;
    std::uint64_t hi = high();
    std::uint64_t lo = lo_;
    if (shift > 0) {
      // Add half of the last kept unit, then drop `shift` bits.
      const int h = shift - 1;
      const std::uint64_t half_lo = h < 64 ? std::uint64_t{1} << static_cast<unsigned>(h) : 0U;
      const std::uint64_t half_hi = h >= 64 ? std::uint64_t{1} << static_cast<unsigned>(h - 64) : 0U;
      const std::uint64_t sum_lo = lo + half_lo;
      hi = hi + half_hi + (sum_lo < lo ? 1U : 0U);
      lo = sum_lo;
      if (shift >= 64) {
        lo = hi >> static_cast<unsigned>(shift - 64);
        hi = 0;
      } else {
        lo = (lo >> static_cast<unsigned>(shift)) | (hi << static_cast<unsigned>(64 - shift));
        hi >>= static_cast<unsigned>(shift);
      }
    }
    if (hi != 0 || lo > static_cast<std::uint64_t>(INT64_MAX)) return 0;
    fits = true;
    const auto magnitude = static_cast<std::int64_t>(lo);
    return negative() ? -magnitude : magnitude;
  }

  // Approximately, for tests and reports.
  constexpr double to_double() const noexcept {
    const double magnitude = static_cast<double>(high()) * 18446744073709551616.0 + static_cast<double>(lo_);
    return negative() ? -magnitude : magnitude;
  }

  friend constexpr WideInteger operator-(const WideInteger& a) noexcept {
    WideInteger r = a;
    r.top_ ^= kNegative;
    return r;
  }
  friend constexpr WideInteger operator+(const WideInteger& a, const WideInteger& b) noexcept {
    return signed_sum(a, b, (b.top_ & kNegative) != 0);
  }
  friend constexpr WideInteger operator-(const WideInteger& a, const WideInteger& b) noexcept {
    return signed_sum(a, b, (b.top_ & kNegative) == 0);
  }
  friend constexpr WideInteger operator*(const WideInteger& a, const WideInteger& b) noexcept {
    if (!a.valid() || !b.valid()) return invalid();
    WideInteger r = multiply_magnitudes(a, b);
    r.set_negative(((a.top_ ^ b.top_) & kNegative) != 0);
    return r;
  }

 private:
  // The top word holds the magnitude's high 62 bits and, above them, the sign and the invalid
  // mark: 16 bytes, which a 32-bit core copies in registers rather than by a library call.
  // Magnitudes stay below 2^126, so that a sum of two never carries out of the 62 bits.
  static constexpr std::uint64_t kTopLimit = std::uint64_t{1} << 62U;
  static constexpr std::uint64_t kHighMask = kTopLimit - 1U;
  static constexpr std::uint64_t kNegative = std::uint64_t{1} << 63U;
  static constexpr std::uint64_t kInvalid = std::uint64_t{1} << 62U;

  constexpr std::uint64_t high() const noexcept { return top_ & kHighMask; }

  static constexpr WideInteger from_magnitude(std::uint64_t hi, std::uint64_t lo) noexcept {
    if (hi >= kTopLimit) return invalid();
    WideInteger w;
    w.top_ = hi;
    w.lo_ = lo;
    return w;
  }
  // Results are built in place and their sign set there (no copies: on a 32-bit core at -Os a
  // copy of this struct is a library call).
  constexpr void set_negative(bool negative) noexcept {
    if (negative && valid()) top_ |= kNegative;
  }
  // a + b with b's sign given (so that a − b needs no negated copy of b).
  static constexpr WideInteger signed_sum(const WideInteger& a, const WideInteger& b, bool b_negative) noexcept {
    if (!a.valid() || !b.valid()) return invalid();
    const bool a_negative = (a.top_ & kNegative) != 0;
    if (a_negative == b_negative) {
      WideInteger r = add_magnitudes(a, b);
      r.set_negative(a_negative);
      return r;
    }
    // Opposite signs: the larger magnitude less the smaller, with the larger's sign.
    const bool b_larger = magnitude_less(a, b);
    WideInteger r = b_larger ? subtract_magnitudes(b, a) : subtract_magnitudes(a, b);
    r.set_negative(b_larger ? b_negative : a_negative);
    return r;
  }
  static constexpr bool magnitude_less(const WideInteger& a, const WideInteger& b) noexcept {
    return a.high() < b.high() || (a.high() == b.high() && a.lo_ < b.lo_);
  }
  static constexpr WideInteger add_magnitudes(const WideInteger& a, const WideInteger& b) noexcept {
    const std::uint64_t lo = a.lo_ + b.lo_;
    return from_magnitude(a.high() + b.high() + (lo < a.lo_ ? 1U : 0U), lo);
  }
  // |a| ≥ |b|.
  static constexpr WideInteger subtract_magnitudes(const WideInteger& a, const WideInteger& b) noexcept {
    const std::uint64_t lo = a.lo_ - b.lo_;
    return from_magnitude(a.high() - b.high() - (a.lo_ < b.lo_ ? 1U : 0U), lo);
  }
  // The 128-bit product of two 64-bit words, from four 32-bit products, or from one when both fit
  // 32 bits: the polynomials' first products are of raw 32-bit moments, and on a core without a
  // 32 × 32 → 64 multiply (ARMv6-M) each product is a library call.
  static constexpr void multiply_words(std::uint64_t a, std::uint64_t b, std::uint64_t& hi, std::uint64_t& lo) noexcept {
    constexpr std::uint64_t kLow = 0xFFFFFFFFU;
    const std::uint64_t a0 = a & kLow;
    const std::uint64_t a1 = a >> 32U;
    const std::uint64_t b0 = b & kLow;
    const std::uint64_t b1 = b >> 32U;
    if (a1 == 0 && b1 == 0) {
      lo = a0 * b0;
      hi = 0;
      return;
    }
    const std::uint64_t p00 = a0 * b0;
    const std::uint64_t p01 = a0 * b1;
    const std::uint64_t p10 = a1 * b0;
    const std::uint64_t p11 = a1 * b1;
    const std::uint64_t middle = (p00 >> 32U) + (p01 & kLow) + (p10 & kLow);
    lo = (p00 & kLow) | (middle << 32U);
    hi = p11 + (p01 >> 32U) + (p10 >> 32U) + (middle >> 32U);
  }
  static constexpr WideInteger multiply_magnitudes(const WideInteger& a, const WideInteger& b) noexcept {
    const std::uint64_t a_hi = a.high();
    const std::uint64_t b_hi = b.high();
    if (a_hi != 0 && b_hi != 0) return invalid();
    // (a_hi 2^64 + a_lo)(b_hi 2^64 + b_lo) with at most one of the high words nonzero.
    std::uint64_t hi = 0;
    std::uint64_t lo = 0;
    multiply_words(a.lo_, b.lo_, hi, lo);
    const std::uint64_t high_word = a_hi != 0 ? a_hi : b_hi;
    const std::uint64_t other_low = a_hi != 0 ? b.lo_ : a.lo_;
    if (high_word != 0) {
      std::uint64_t cross_hi = 0;
      std::uint64_t cross_lo = 0;
      multiply_words(high_word, other_low, cross_hi, cross_lo);
      if (cross_hi != 0 || cross_lo >= kTopLimit || hi + cross_lo < hi) return invalid();
      hi += cross_lo;
    }
    return from_magnitude(hi, lo);
  }

  std::uint64_t top_ = 0;  // sign, invalid mark, high 62 bits of the magnitude
  std::uint64_t lo_ = 0;
};

// Polynomial code is generic in its scalar and may name a square root it never takes here (the
// invariants that mix orders); an integer has none: invalid.
constexpr WideInteger sqrt(const WideInteger& /*x*/) noexcept { return WideInteger::invalid(); }

}  // namespace vservo::fixed
