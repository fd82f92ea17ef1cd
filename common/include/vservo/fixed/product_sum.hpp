// A sum of products of fixed-point values rounded once: Σ aₖ·bₖ with each product exact in 64 bits
// (2F fraction bits), the sum exact, and one rounding to nearest (ties away from zero, as every
// operation of fixed_point.hpp) at the end. The result is within ½ ulp of the exact sum of products
// of the stored operands; the same sum of operator* products rounds each (n terms: up to n/2 ulp).
// It is also the cheap form on a 32-bit core, where operator* and operator+ round and range-check
// every term.
//
// Range: the sum is held as two 64-bit sums, of the terms' low 32-bit words (unsigned) and of
// their high words (signed), which no 2³² terms can overflow: a product and two 64-bit adds a term
// (ARMv7-M: SMULL, ADDS, ADC, ADDS, ADC), no test. value() joins them into the exact sum, which
// is far beyond the format's range (2⁶³ / 2^2F is 2²³ for Q11.20) if it does not fit 64 bits:
// then the clamped end of the range on its side, counted as a saturation (fixed_point.hpp), as is
// a rounded sum beyond the 32-bit range.
#pragma once

#include <cstdint>

#include "vservo/fixed/fixed_point.hpp"

namespace vservo::fixed {

template <typename Fx>
class ProductSum {
 public:
  constexpr ProductSum() noexcept = default;

  [[gnu::always_inline]] constexpr void add(Fx a, Fx b) noexcept { accumulate(product(a, b)); }
  // −(a·b): the product's magnitude is below 2⁶², its negation defined.
  [[gnu::always_inline]] constexpr void subtract(Fx a, Fx b) noexcept { accumulate(-product(a, b)); }
  // A term without a product: a · 1, exact.
  [[gnu::always_inline]] constexpr void add(Fx a) noexcept { accumulate(detail::scale_up(a.raw(), Fx::kFractionBits)); }

  constexpr Fx value() const noexcept {
    // The exact sum is high · 2³² + low, low < 2³²: it fits 64 bits when −2³¹ ≤ high < 2³¹.
    const std::int64_t high = high_words_ + static_cast<std::int64_t>(low_words_ >> 32U);
    const auto low = static_cast<std::int64_t>(low_words_ & 0xffffffffU);
    if (high >= kWord / 2 || high < -kWord / 2) {
      detail::note_saturation();
      return high > 0 ? Fx::max() : Fx::lowest();
    }
    return Fx::from_raw(detail::round_shift(high * kWord + low, Fx::kFractionBits));
  }

 private:
  static constexpr std::int64_t kWord = 4294967296;  // 2³²

  [[gnu::always_inline]] static constexpr std::int64_t product(Fx a, Fx b) noexcept {
    return std::int64_t{a.raw()} * std::int64_t{b.raw()};
  }

  // term = high · 2³² + low with low its low word read unsigned, high = ⌊term / 2³²⌋ (written
  // without shifting a negative value).
  [[gnu::always_inline]] constexpr void accumulate(std::int64_t term) noexcept {
    const auto bits = static_cast<std::uint64_t>(term);
    low_words_ += bits & 0xffffffffU;
    high_words_ += static_cast<std::int64_t>(bits >> 32U) - (term < 0 ? kWord : 0);
  }

  std::uint64_t low_words_ = 0;
  std::int64_t high_words_ = 0;
};

}  // namespace vservo::fixed
