// A saturating binary fixed-point scalar for cores without an FPU (Cortex-M0+, M3): 32-bit storage,
// 64-bit intermediates, FractionBits of fraction (Fixed<16> is Q15.16 plus the sign: ±32767.99998
// in steps of 2⁻¹⁶ ≈ 1.5e-5). It is written to stand in for `S` in the core's templates: the
// arithmetic operators, comparisons, the functions the core calls unqualified (sqrt, abs, floor, atan2,
// sin, cos, exp, isfinite: found by argument-dependent lookup), Eigen::NumTraits and
// std::numeric_limits. docs/math.md, "Fixed point", gives the choice of format and the error bounds
// the tests measure.
//
// Rounding: every operation rounds to nearest, ties away from zero (so that −(a·b) = (−a)·b and
// −(a/b) = (−a)/b exactly); +, −, ×, ÷, conversion from double and sqrt are correctly rounded (error
// ≤ ½ ulp of the exact result of the stored operands); atan2, sin, cos and exp come from 30-bit
// integer kernels whose own error is far below one ulp of any FractionBits ≤ 24 (bounds next to each).
//
// Overflow: a result beyond the range is clamped to ±max (the range is symmetric: INT32_MIN is
// never produced, so negation and abs cannot overflow) and counted by a sticky saturation counter
// (saturation_count()); so are division by zero, the square root of a negative number and a NaN
// converted from floating point. The counter is what tells a caller that a result is not to be
// trusted: there is no infinity and no NaN, and isfinite() is always true. It is one counter for the
// program (the arithmetic has no context to carry one), read and cleared by the single thread that
// runs the control step; nothing here runs in an interrupt.
//
// Everything is integer arithmetic on int32/int64/uint64 with well-defined operations only: no
// signed overflow, no shifts of negative values (magnitudes are shifted as unsigned), no left shift
// into the sign bit. Conversions from double are for configuration, tests and the host.
#pragma once

#include <cstdint>
#include <limits>
#include <type_traits>

#include <Eigen/Core>

namespace vservo::fixed {

namespace detail {

inline std::uint32_t& saturation_counter() noexcept {
  static std::uint32_t count = 0;
  return count;
}

// Out of line and cold: the arithmetic's fast path is the compare that finds no overflow.
[[gnu::noinline, gnu::cold]] inline void note_saturation() noexcept {
  std::uint32_t& count = saturation_counter();
  if (count != std::numeric_limits<std::uint32_t>::max()) ++count;
}

constexpr std::uint64_t magnitude(std::int64_t v) noexcept {
  // −v overflows for INT64_MIN only; the unsigned negation is defined for every value.
  return v < 0 ? std::uint64_t{0} - static_cast<std::uint64_t>(v) : static_cast<std::uint64_t>(v);
}

// A magnitude below 2⁶³ with a sign, back to int64.
constexpr std::int64_t with_sign(std::uint64_t m, bool negative) noexcept {
  const auto v = static_cast<std::int64_t>(m);
  return negative ? -v : v;
}

// v / 2^s rounded to nearest, ties away from zero (s in 1…62, |v| < 2⁶³).
constexpr std::int64_t round_shift(std::int64_t v, int s) noexcept {
  const std::uint64_t half = std::uint64_t{1} << static_cast<unsigned>(s - 1);
  return with_sign((magnitude(v) + half) >> static_cast<unsigned>(s), v < 0);
}

// v / 2^s rounded to nearest, ties away from zero, for |v| < 2⁶² (a product of two int32, s in
// 1…31), without branches: ⌊(v + 2^(s−1) − [v < 0]) / 2^s⌋ is the same rounding (for v = −m < 0 it
// is −⌊(m + 2^(s−1)) / 2^s⌋), and the floor is an unsigned shift of v offset by 2⁶², no shift of a
// negative value. Inlined: it is the multiply's whole rounding (ARMv7-M: adds, adc, two shifts).
constexpr std::int64_t round_shift_product(std::int64_t v, int s) noexcept {
  constexpr std::uint64_t offset = std::uint64_t{1} << 62U;
  const std::uint64_t half = (std::uint64_t{1} << static_cast<unsigned>(s - 1)) - (v < 0 ? 1U : 0U);
  const std::uint64_t shifted = (static_cast<std::uint64_t>(v) + offset + half) >> static_cast<unsigned>(s);
  return static_cast<std::int64_t>(shifted - (offset >> static_cast<unsigned>(s)));
}

// ⌊n / d⌋ and n mod d for d ≠ 0 and n < 2³² d (the quotient fits a word), in two 32-bit divisions
// (ARMv7-M's UDIV) rather than the library's 64-bit long division: Knuth's algorithm D with two
// 16-bit digits (Hacker's Delight, divlu). With d normalised to v = d · 2^s (top bit set), each
// digit is estimated from v's high half and is then at most 2 too large, which the comparison with
// v's low half corrects.
struct QuotientAndRemainder {
  std::uint32_t quotient;
  std::uint32_t remainder;
};

constexpr std::uint32_t corrected_digit(std::uint32_t estimate, std::uint32_t rhat, std::uint32_t next,
                                        std::uint32_t vn1, std::uint32_t vn0) noexcept {
  constexpr std::uint32_t kBase = 65536;
  // estimate < kBase before the product estimate · vn0, so that it stays within a word.
  while (estimate >= kBase || estimate * vn0 > kBase * rhat + next) {
    --estimate;
    rhat += vn1;
    if (rhat >= kBase) break;
  }
  return estimate;
}

constexpr QuotientAndRemainder divide_narrow(std::uint64_t n, std::uint32_t d) noexcept {
  constexpr std::uint32_t kBase = 65536;
  const auto s = static_cast<unsigned>(__builtin_clz(d));
  const std::uint32_t v = d << s;
  const std::uint32_t vn1 = v >> 16U;
  const std::uint32_t vn0 = v & 0xFFFFU;
  const std::uint64_t shifted = n << s;  // < 2³² v: no bit lost
  const auto un32 = static_cast<std::uint32_t>(shifted >> 32U);
  const auto un10 = static_cast<std::uint32_t>(shifted);
  const std::uint32_t un1 = un10 >> 16U;
  const std::uint32_t un0 = un10 & 0xFFFFU;
  const std::uint32_t q1 = corrected_digit(un32 / vn1, un32 % vn1, un1, vn1, vn0);
  const std::uint32_t un21 = un32 * kBase + un1 - q1 * v;  // the partial remainder, < v (words wrap)
  const std::uint32_t q0 = corrected_digit(un21 / vn1, un21 % vn1, un0, vn1, vn0);
  return {q1 * kBase + q0, (un21 * kBase + un0 - q0 * v) >> s};
}

// ⌊v / 2^s⌋ for any sign of v (s in 0…62): the arithmetic shift, written without shifting a
// negative value.
constexpr std::int64_t floor_shift(std::int64_t v, int s) noexcept {
  if (v >= 0) return static_cast<std::int64_t>(static_cast<std::uint64_t>(v) >> static_cast<unsigned>(s));
  const std::uint64_t m = static_cast<std::uint64_t>(-(v + 1)) >> static_cast<unsigned>(s);
  return -static_cast<std::int64_t>(m) - 1;
}

// v · 2^s for |v| · 2^s < 2⁶³, by multiplication (a left shift of a negative value is undefined in C++17).
constexpr std::int64_t scale_up(std::int64_t v, int s) noexcept {
  return v * static_cast<std::int64_t>(std::uint64_t{1} << static_cast<unsigned>(s));
}

// ⌊√u⌋ by the digit-by-digit method (one result bit per step), started at the highest power of 4
// not above u (from its leading zeros) and run in 32-bit words when u fits one: the root of a
// 32-bit u has 16 bits, and ARMv7-M has no 64-bit registers, so each 64-bit step costs twice.
template <typename U>
constexpr U isqrt_digits(U u, U bit) noexcept {
  U root = 0;
  while (bit != 0) {
    if (u >= root + bit) {
      u -= root + bit;
      root = (root >> 1U) + bit;
    } else {
      root >>= 1U;
    }
    bit >>= 2U;
  }
  return root;
}

// The same digits for 2³² ≤ u < 2⁵⁶, taken two bits of u at a time into a remainder that stays in
// a word: after each step rem ≤ 2·root with root < 2²⁸, so 4·rem + 3 < 2³¹. The pairs come from
// the high word, then the low one (32-bit shifts only).
struct RootAndRemainder {
  std::uint32_t root;
  std::uint32_t remainder;
};

constexpr RootAndRemainder isqrt_pairs(RootAndRemainder r, std::uint32_t word, int top_shift) noexcept {
  for (int shift = top_shift; shift >= 0; shift -= 2) {
    r.remainder = (r.remainder << 2U) | ((word >> static_cast<unsigned>(shift)) & 3U);
    r.root <<= 1U;
    const std::uint32_t trial = (r.root << 1U) | 1U;
    if (r.remainder >= trial) {
      r.remainder -= trial;
      r.root |= 1U;
    }
  }
  return r;
}

constexpr std::uint64_t isqrt(std::uint64_t u) noexcept {
  if (u == 0) return 0;
  const auto top = static_cast<unsigned>(63 - __builtin_clzll(u)) & ~1U;  // an even bit index
  if (u <= std::numeric_limits<std::uint32_t>::max()) {
    return isqrt_digits<std::uint32_t>(static_cast<std::uint32_t>(u), std::uint32_t{1} << top);
  }
  if (u < (std::uint64_t{1} << 56U)) {
    const RootAndRemainder high = isqrt_pairs({0, 0}, static_cast<std::uint32_t>(u >> 32U), static_cast<int>(top) - 32);
    return isqrt_pairs(high, static_cast<std::uint32_t>(u), 30).root;
  }
  return isqrt_digits<std::uint64_t>(u, std::uint64_t{1} << top);
}

// The CORDIC kernels work with angles in Q30 radians (π = 3 373 259 426 · 2⁻³⁰) and coordinates
// scaled to 30 bits. atan(2⁻ⁱ) · 2³⁰ rounded, i = 0…31.
inline constexpr std::int64_t kAtanTable[32] = {
    843314857, 497837829, 263043837, 133525159, 67021687, 33543516, 16775851, 8388437,
    4194283,   2097149,   1048576,   524288,    262144,   131072,   65536,    32768,
    16384,     8192,      4096,      2048,      1024,     512,      256,      128,
    64,        32,        16,        8,         4,        2,        1,        0};
inline constexpr int kCordicSteps = 31;
inline constexpr int kAngleBits = 30;
inline constexpr std::int64_t kPiQ30 = 3373259426;
inline constexpr std::int64_t kHalfPiQ30 = 1686629713;
// Π cos(atan 2⁻ⁱ) over the 31 steps, · 2³⁰: the inverse of the CORDIC gain.
inline constexpr std::int64_t kInverseGainQ30 = 652032874;
inline constexpr std::int64_t kLn2Q30 = 744261118;
inline constexpr std::int64_t kInverseLn2Q30 = 1549082005;
inline constexpr auto kOneQ30 = static_cast<std::int64_t>(std::uint64_t{1} << 30U);

// atan2(y, x) in Q30 radians, in (−π, π], for |x|, |y| < 2⁶². CORDIC vectoring (Volder 1959): the
// vector is first brought into the right half-plane (a turn by π), scaled so that its larger
// coordinate has 30 bits, then turned towards the x axis by ±atan 2⁻ⁱ, summing the turns. After n
// steps the angle left over is below atan 2^−(n−1); the table's rounding adds ≤ ½ unit per step and
// the truncated shifts perturb y by ≤ 1 unit per step, i.e. ≤ 2⁻³⁰/x ≤ 2⁻³⁰ rad each once x ≥ 2³⁰:
// in all ≤ 2⁻³⁰ (residue) + 31 · ½ · 2⁻³⁰ + 31 · 2⁻³⁰ ≈ 48 · 2⁻³⁰ ≈ 4.5e-8 rad.
constexpr std::int64_t atan2_q30(std::int64_t y, std::int64_t x) noexcept {
  if (x == 0 && y == 0) return 0;
  std::int64_t angle = 0;
  if (x < 0) {
    angle = y < 0 ? -kPiQ30 : kPiQ30;
    x = -x;
    y = -y;
  }
  // Scale to 2²⁹ ≤ max(|x|, |y|) < 2³⁰ (or shift down when larger): room for the gain 1.65 and √2.
  std::uint64_t largest = magnitude(x) > magnitude(y) ? magnitude(x) : magnitude(y);
  int up = 0;
  while (largest < (std::uint64_t{1} << 29U)) {
    largest <<= 1U;
    ++up;
  }
  int down = 0;
  while (largest >= (std::uint64_t{1} << 30U)) {
    largest >>= 1U;
    ++down;
  }
  x = down > 0 ? floor_shift(x, down) : scale_up(x, up);
  y = down > 0 ? floor_shift(y, down) : scale_up(y, up);
  for (int i = 0; i < kCordicSteps; ++i) {
    const std::int64_t dx = floor_shift(y, i);
    const std::int64_t dy = floor_shift(x, i);
    if (y > 0) {
      x += dx;
      y -= dy;
      angle += kAtanTable[i];
    } else {
      x -= dx;
      y += dy;
      angle -= kAtanTable[i];
    }
  }
  return angle;
}

struct SinCosQ30 {
  std::int64_t sin;
  std::int64_t cos;
};

// sin and cos of an angle in Q30 radians (|θ| < 2⁶¹), each in Q30. The angle is reduced into
// [−π, π] by multiples of 2π (exact in Q30 up to the rounding of π, 2⁻³¹ rad per turn), then into
// [−π/2, π/2] by a turn of π (which negates both); CORDIC rotation from (1/gain, 0) turns the vector
// by ±atan 2⁻ⁱ until the angle left is below atan 2⁻³⁰. Error: the residual angle ≤ 2⁻³⁰, ≤ 1 unit
// per step from the truncated shifts (31 · 2⁻³⁰), the table's and the gain's rounding: ≤ 36 · 2⁻³⁰
// ≈ 3.4e-8 in either output, plus 0.15 · 2⁻³⁰ per turn removed (2π in Q30 is 0.14 units short).
constexpr SinCosQ30 sincos_q30(std::int64_t theta) noexcept {
  // θ − 2π ⌊(θ + π) / 2π⌋ lies in [−π, π).
  constexpr std::int64_t turn = 2 * kPiQ30;
  const std::int64_t shifted = theta + kPiQ30;
  const std::int64_t turns = shifted >= 0 ? shifted / turn : -((turn - 1 - shifted) / turn);
  theta -= turns * turn;
  bool negate = false;
  if (theta > kHalfPiQ30) {
    theta -= kPiQ30;
    negate = true;
  } else if (theta < -kHalfPiQ30) {
    theta += kPiQ30;
    negate = true;
  }
  std::int64_t x = kInverseGainQ30;
  std::int64_t y = 0;
  for (int i = 0; i < kCordicSteps; ++i) {
    const std::int64_t dx = floor_shift(y, i);
    const std::int64_t dy = floor_shift(x, i);
    if (theta >= 0) {
      x -= dx;
      y += dy;
      theta -= kAtanTable[i];
    } else {
      x += dx;
      y -= dy;
      theta += kAtanTable[i];
    }
  }
  return negate ? SinCosQ30{-y, -x} : SinCosQ30{y, x};
}

// (a · b) / 2³⁰ rounded, for Q30 operands below 2³² in magnitude.
constexpr std::int64_t mul_q30(std::int64_t a, std::int64_t b) noexcept { return round_shift(a * b, kAngleBits); }

// exp(r) in Q30 for |r| ≤ ½ ln 2 (given in Q30), by its Taylor series to r¹¹/11! (truncation below
// 0.35¹²/12! = 6e-15) evaluated by Horner's rule: ≤ ½ unit per product, 12 of them: ≤ 6 · 2⁻³⁰.
constexpr std::int64_t exp_reduced_q30(std::int64_t r) noexcept {
  std::int64_t sum = kOneQ30;
  for (std::int64_t k = 11; k >= 1; --k) sum = kOneQ30 + mul_q30(sum, r) / k;
  return sum;
}

}  // namespace detail

// The saturations (overflows clamped, divisions by zero, square roots of negatives, NaN converted)
// since the last clear_saturation(), itself saturating at 2³² − 1.
inline std::uint32_t saturation_count() noexcept { return detail::saturation_counter(); }
inline void clear_saturation() noexcept { detail::saturation_counter() = 0; }

template <int FractionBits>
class Fixed {
  static_assert(FractionBits >= 1 && FractionBits <= 30, "a 32-bit word with a sign bit and at least one integer bit");

 public:
  using Raw = std::int32_t;
  static constexpr int kFractionBits = FractionBits;
  static constexpr Raw kRawMax = std::numeric_limits<Raw>::max();
  static constexpr Raw kRawMin = -kRawMax;
  static constexpr auto kOne = static_cast<std::int64_t>(std::uint64_t{1} << static_cast<unsigned>(FractionBits));

  // Default-initialised, indeterminate, as int and float are: Eigen's fixed-size storage and the
  // Jets then cost no stores they overwrite. Fixed{} (value-initialised) is zero.
  // cppcheck-suppress uninitMemberVar ; indeterminate by design, as a built-in arithmetic type is
  Fixed() noexcept = default;

  template <typename A, std::enable_if_t<std::is_integral_v<A>, int> = 0>
  constexpr explicit Fixed(A value) noexcept : raw_(raw_from_integer(value)) {}

  // Rounded to nearest (≤ ½ ulp), clamped and counted beyond the range; NaN gives 0, counted.
  template <typename A, std::enable_if_t<std::is_floating_point_v<A>, int> = 0>
  constexpr explicit Fixed(A value) noexcept : raw_(raw_from_double(static_cast<double>(value))) {}

  // The stored integer: the value times 2^FractionBits. INT32_MIN is clamped to −INT32_MAX (counted).
  [[gnu::always_inline]] static constexpr Fixed from_raw(std::int64_t raw) noexcept { return Fixed(Tag{}, saturate(raw)); }
  constexpr Raw raw() const noexcept { return raw_; }

  static constexpr Fixed max() noexcept { return Fixed(Tag{}, kRawMax); }
  static constexpr Fixed lowest() noexcept { return Fixed(Tag{}, kRawMin); }
  static constexpr Fixed ulp() noexcept { return Fixed(Tag{}, 1); }

  constexpr double to_double() const noexcept { return static_cast<double>(raw_) / static_cast<double>(kOne); }
  constexpr explicit operator double() const noexcept { return to_double(); }
  // Rounded from the exact double (float's 24 bits cannot hold every 32-bit value).
  constexpr explicit operator float() const noexcept { return static_cast<float>(to_double()); }
  // Truncated toward zero, as a float-to-integer conversion is.
  template <typename I, std::enable_if_t<std::is_integral_v<I>, int> = 0>
  constexpr explicit operator I() const noexcept {
    const std::int64_t whole = with_sign_trunc(raw_);
    return static_cast<I>(whole);
  }

  constexpr Fixed operator-() const noexcept { return Fixed(Tag{}, -raw_); }
  constexpr Fixed operator+() const noexcept { return *this; }

  // Not forced inline: at -Os a call per operation costs more than the arithmetic (a product is
  // SMULL, the rounding and a compare against the range), but forced, the M3 image outgrows its
  // flash budget (+28 KiB; + and − alone, +6 KiB for 1 % of the step); the compiler chooses. Their
  // range check, from_raw, is forced into each of them: one call per operation rather than two
  // (7 % of the Cortex-M3's step for 1.6 KiB; docs/benchmarks.md).
  friend constexpr Fixed operator+(Fixed a, Fixed b) noexcept {
    return from_raw(std::int64_t{a.raw_} + std::int64_t{b.raw_});
  }
  friend constexpr Fixed operator-(Fixed a, Fixed b) noexcept {
    return from_raw(std::int64_t{a.raw_} - std::int64_t{b.raw_});
  }
  // The exact product has 2·FractionBits of fraction; rounded back to FractionBits (≤ ½ ulp).
  friend constexpr Fixed operator*(Fixed a, Fixed b) noexcept {
    return from_raw(detail::round_shift_product(std::int64_t{a.raw_} * std::int64_t{b.raw_}, FractionBits));
  }
  // (a · 2^F) / b rounded to nearest (≤ ½ ulp); b = 0 gives ±max (0 for 0/0), counted.
  friend constexpr Fixed operator/(Fixed a, Fixed b) noexcept {
    if (b.raw_ == 0) {
      detail::note_saturation();
      return a.raw_ == 0 ? Fixed() : (a.raw_ > 0 ? max() : lowest());
    }
    const std::uint64_t n = detail::magnitude(detail::scale_up(a.raw_, FractionBits));
    const auto d = static_cast<std::uint32_t>(detail::magnitude(b.raw_));
    const std::uint64_t rounded = n + d / 2;
    const bool negative = (a.raw_ < 0) != (b.raw_ < 0);
    // The quotient is beyond the range exactly when it is 2³¹ or more.
    if (rounded >= (std::uint64_t{d} << 31U)) {
      detail::note_saturation();
      return negative ? lowest() : max();
    }
    // One 32-bit division when the dividend fits a word (a quotient of a small |a|).
    const std::uint32_t q = rounded <= std::numeric_limits<std::uint32_t>::max()
                                ? static_cast<std::uint32_t>(rounded) / d
                                : detail::divide_narrow(rounded, d).quotient;
    return Fixed(Tag{}, static_cast<Raw>(detail::with_sign(q, negative)));
  }

  constexpr Fixed& operator+=(Fixed b) noexcept { return *this = *this + b; }
  constexpr Fixed& operator-=(Fixed b) noexcept { return *this = *this - b; }
  constexpr Fixed& operator*=(Fixed b) noexcept { return *this = *this * b; }
  constexpr Fixed& operator/=(Fixed b) noexcept { return *this = *this / b; }

  friend constexpr bool operator==(Fixed a, Fixed b) noexcept { return a.raw_ == b.raw_; }
  friend constexpr bool operator!=(Fixed a, Fixed b) noexcept { return a.raw_ != b.raw_; }
  friend constexpr bool operator<(Fixed a, Fixed b) noexcept { return a.raw_ < b.raw_; }
  friend constexpr bool operator<=(Fixed a, Fixed b) noexcept { return a.raw_ <= b.raw_; }
  friend constexpr bool operator>(Fixed a, Fixed b) noexcept { return a.raw_ > b.raw_; }
  friend constexpr bool operator>=(Fixed a, Fixed b) noexcept { return a.raw_ >= b.raw_; }

 private:
  struct Tag {};
  constexpr Fixed(Tag /*raw*/, Raw raw) noexcept : raw_(raw) {}

  [[gnu::always_inline]] static constexpr Raw saturate(std::int64_t raw) noexcept {
    if (raw > kRawMax) {
      detail::note_saturation();
      return kRawMax;
    }
    if (raw < kRawMin) {
      detail::note_saturation();
      return kRawMin;
    }
    return static_cast<Raw>(raw);
  }

  static constexpr std::int64_t with_sign_trunc(Raw raw) noexcept {
    return detail::with_sign(detail::magnitude(raw) >> static_cast<unsigned>(FractionBits), raw < 0);
  }

  template <typename A>
  static constexpr Raw raw_from_integer(A value) noexcept {
    constexpr auto limit =
        static_cast<std::int64_t>(static_cast<std::uint64_t>(kRawMax) >> static_cast<unsigned>(FractionBits));
    if constexpr (std::is_signed_v<A>) {
      const auto v = static_cast<std::int64_t>(value);
      if (v > limit || v < -limit) return saturate(v > 0 ? std::int64_t{kRawMax} + 1 : std::int64_t{kRawMin} - 1);
      return static_cast<Raw>(detail::scale_up(v, FractionBits));
    } else {
      const auto v = static_cast<std::uint64_t>(value);
      if (v > static_cast<std::uint64_t>(limit)) return saturate(std::int64_t{kRawMax} + 1);
      return static_cast<Raw>(detail::scale_up(static_cast<std::int64_t>(v), FractionBits));
    }
  }

  static constexpr Raw raw_from_double(double value) noexcept {
    if (!(value == value)) {  // NaN
      detail::note_saturation();
      return 0;
    }
    const double scaled = value * static_cast<double>(kOne);
    const double bound = static_cast<double>(kRawMax) + 0.5;
    if (scaled >= bound) return saturate(std::int64_t{kRawMax} + 1);
    if (scaled <= -bound) return saturate(std::int64_t{kRawMin} - 1);
    // Rounded on the magnitude, ties away from zero. Not by truncating |scaled| + ½, which the
    // addition itself rounds (0.49999999999999994 + 0.5 is 1 in double): the fraction of a double
    // below 2³¹ is exact.
    const double m = scaled >= 0.0 ? scaled : -scaled;
    const auto whole = static_cast<std::int64_t>(m);
    const double fraction = m - static_cast<double>(whole);
    const std::int64_t rounded = fraction >= 0.5 ? whole + 1 : whole;
    return static_cast<Raw>(scaled >= 0.0 ? rounded : -rounded);
  }

  Raw raw_;
};

// n · x for an integer n, exact (an integer times the raw value) and range-checked: Fixed<F>(n) · x
// bit for bit wherever n itself is in range, without the multiply's rounding.
template <int F>
constexpr Fixed<F> integer_multiple(int n, Fixed<F> x) noexcept {
  return Fixed<F>::from_raw(std::int64_t{n} * std::int64_t{x.raw()});
}

// x · 2^k, as std::ldexp: exact for k ≥ 0 (range-checked), rounded to nearest for k < 0.
template <int F>
constexpr Fixed<F> ldexp(Fixed<F> x, int k) noexcept {
  if (k >= 0) return Fixed<F>::from_raw(detail::scale_up(x.raw(), k < 31 ? k : 31));  // 2³¹ · raw < 2⁶³
  if (k < -62) return Fixed<F>(0);
  return Fixed<F>::from_raw(detail::round_shift(x.raw(), -k));
}

template <int F>
constexpr Fixed<F> abs(Fixed<F> x) noexcept {
  return x.raw() < 0 ? -x : x;
}

// ⌊x⌋, exact (wrap_angle's turn count). ⌊x⌋ of the most negative values is below the range: clamped.
template <int F>
constexpr Fixed<F> floor(Fixed<F> x) noexcept {
  return Fixed<F>::from_raw(detail::scale_up(detail::floor_shift(x.raw(), F), F));
}

// Correctly rounded: √(r · 2^F) for the raw r, to the nearest integer (≤ ½ ulp). The root of a raw
// below 2³¹ is below 2^((31 + F)/2) ≤ 2³¹: it never overflows. A negative argument gives 0, counted.
template <int F>
constexpr Fixed<F> sqrt(Fixed<F> x) noexcept {
  if (x.raw() < 0) {
    detail::note_saturation();
    return Fixed<F>();
  }
  const std::uint64_t u = static_cast<std::uint64_t>(x.raw()) << static_cast<unsigned>(F);
  const std::uint64_t root = detail::isqrt(u);
  // (root + ½)² = root² + root + ¼: round up when u exceeds root² + root.
  const std::uint64_t rounded = u - root * root > root ? root + 1 : root;
  return Fixed<F>::from_raw(static_cast<std::int64_t>(rounded));
}

// Q30 radians to Fixed<F>, rounded (F ≤ 30).
template <int F>
constexpr Fixed<F> from_q30(std::int64_t q30) noexcept {
  if constexpr (F == detail::kAngleBits) {
    return Fixed<F>::from_raw(q30);
  } else {
    return Fixed<F>::from_raw(detail::round_shift(q30, detail::kAngleBits - F));
  }
}

template <int F>
constexpr std::int64_t to_q30(Fixed<F> x) noexcept {
  return detail::scale_up(x.raw(), detail::kAngleBits - F);
}

// Within ½ ulp + 4.5e-8 rad of the exact atan2 of the stored operands (detail::atan2_q30); ±π needs
// two integer bits (F ≤ 29), beyond which the result saturates.
template <int F>
constexpr Fixed<F> atan2(Fixed<F> y, Fixed<F> x) noexcept {
  return from_q30<F>(detail::atan2_q30(y.raw(), x.raw()));
}

// Within ½ ulp + 3.4e-8 of the exact value for |x| ≤ π, plus 1.4e-10 per turn beyond
// (detail::sincos_q30).
template <int F>
constexpr Fixed<F> sin(Fixed<F> x) noexcept {
  return from_q30<F>(detail::sincos_q30(to_q30(x)).sin);
}
template <int F>
constexpr Fixed<F> cos(Fixed<F> x) noexcept {
  return from_q30<F>(detail::sincos_q30(to_q30(x)).cos);
}

// exp(x) = 2^k exp(r), k = round(x / ln 2), r = x − k ln 2 (|r| ≤ ½ ln 2 + 2⁻³⁰), exp(r) by its series
// in Q30 (detail::exp_reduced_q30, ≤ 6 · 2⁻³⁰ relative), then shifted by k with rounding: within
// ½ ulp + 1e-8 · exp(x) of the exact value. Results beyond the range saturate (counted); below ½ ulp
// they round to 0 (underflow is not an error).
template <int F>
constexpr Fixed<F> exp(Fixed<F> x) noexcept {
  // k from x / ln 2 in Q(F + 30), rounded.
  const std::int64_t k = detail::round_shift(std::int64_t{x.raw()} * detail::kInverseLn2Q30, F + detail::kAngleBits);
  constexpr std::int64_t largest_exponent = 31 - F;  // 2^(31 − F) is beyond the range
  if (k > largest_exponent) {
    detail::note_saturation();
    return Fixed<F>::max();
  }
  if (k < -(F + 2)) return Fixed<F>();  // exp(x) < 2^−(F + 1.5): rounds to 0
  const std::int64_t r = to_q30(x) - k * detail::kLn2Q30;
  const std::int64_t e = detail::exp_reduced_q30(r);  // in [0.70, 1.42] · 2³⁰
  // e · 2^k from Q30 to Q(F): a right shift by 30 − F − k, or at k = 31 − F a doubling (which
  // saturates unless e < 2³⁰).
  const std::int64_t shift = detail::kAngleBits - F - k;
  if (shift <= 0) return Fixed<F>::from_raw(detail::scale_up(e, static_cast<int>(-shift)));
  return Fixed<F>::from_raw(detail::round_shift(e, static_cast<int>(shift)));
}

// ln x = k ln 2 + ln m for x = m · 2^k, m in [1, 2) (the raw value's leading bit), and
// ln m = 2 atanh t = 2 Σ t^(2n+1)/(2n+1), t = (m − 1)/(m + 1) in [0, 1/3), in Q30: 12 terms leave
// (1/3)^25/25 < 2⁻⁴⁰, and each rounds by at most 2⁻³¹: within ½ ulp + 2⁻²⁶ of the exact value.
// x ≤ 0 has no logarithm: the lowest value, counted as a saturation.
template <int F>
constexpr Fixed<F> log(Fixed<F> x) noexcept {
  if (x.raw() <= 0) {
    detail::note_saturation();
    return Fixed<F>::lowest();
  }
  const auto raw = static_cast<std::uint64_t>(x.raw());
  int top = 0;
  while ((raw >> static_cast<unsigned>(top + 1)) != 0) ++top;
  const std::int64_t m = detail::scale_up(x.raw(), detail::kAngleBits - top);  // in [1, 2) · 2³⁰
  const std::int64_t t = (detail::scale_up(m - detail::kOneQ30, detail::kAngleBits) + (m + detail::kOneQ30) / 2) /
                         (m + detail::kOneQ30);
  const std::int64_t t2 = detail::mul_q30(t, t);
  std::int64_t sum = 0;
  std::int64_t power = t;  // t^(2n+1)
  for (std::int64_t n = 0; n < 12; ++n) {
    sum += (power + n) / (2 * n + 1);
    power = detail::mul_q30(power, t2);
  }
  return from_q30<F>(std::int64_t{top - F} * detail::kLn2Q30 + 2 * sum);
}

// No infinity and no NaN: an overflow saturates and is counted instead (saturation_count()).
template <int F>
constexpr bool isfinite(Fixed<F> /*x*/) noexcept {
  return true;
}
template <int F>
constexpr bool isnan(Fixed<F> /*x*/) noexcept {
  return false;
}
template <int F>
constexpr bool isinf(Fixed<F> /*x*/) noexcept {
  return false;
}

// The value part, as for the arithmetic types and the Jets (jet.hpp): the core's value branches.
template <int F>
constexpr Fixed<F> value_of(Fixed<F> x) noexcept {
  return x;
}

}  // namespace vservo::fixed

// The limits the core reads through std::numeric_limits<S> (epsilon in has_spread, infinity as the
// pseudo-inverse's "no condition number"): epsilon is one ulp, and infinity, which the type lacks,
// is its largest value, so that a check `x <= bound` against it still refuses.
namespace std {

template <int F>
class numeric_limits<vservo::fixed::Fixed<F>> {
  using T = vservo::fixed::Fixed<F>;

 public:
  static constexpr bool is_specialized = true;
  static constexpr bool is_signed = true;
  static constexpr bool is_integer = false;
  static constexpr bool is_exact = true;
  static constexpr bool has_infinity = false;
  static constexpr bool has_quiet_NaN = false;
  static constexpr bool has_signaling_NaN = false;
  static constexpr bool is_bounded = true;
  static constexpr bool is_modulo = false;
  static constexpr int radix = 2;
  static constexpr int digits = 31;
  static constexpr int digits10 = 9;
  static constexpr int max_digits10 = 10;
  static constexpr int min_exponent = 0;
  static constexpr int max_exponent = 0;
  static constexpr int min_exponent10 = 0;
  static constexpr int max_exponent10 = 0;
  static constexpr std::float_round_style round_style = std::round_to_nearest;
  static constexpr T min() noexcept { return T::ulp(); }
  static constexpr T max() noexcept { return T::max(); }
  static constexpr T lowest() noexcept { return T::lowest(); }
  static constexpr T epsilon() noexcept { return T::ulp(); }
  static constexpr T round_error() noexcept { return T(0.5); }
  static constexpr T infinity() noexcept { return T::max(); }
  static constexpr T quiet_NaN() noexcept { return T(); }
  static constexpr T signaling_NaN() noexcept { return T(); }
  static constexpr T denorm_min() noexcept { return T::ulp(); }
};

}  // namespace std

namespace Eigen {

// Eigen sees a real, non-integer scalar that needs its constructor run. epsilon is one ulp;
// dummy_precision (Eigen's isApprox and isZero default) 2⁶ ulp: a few roundings of a 6-term dot
// product, ≈ 1e-3 in Q15.16. The costs are relative to an add of a register pair on ARMv7-M: a
// product is a 64-bit multiply, a rounding and a saturation check.
template <int F>
struct NumTraits<vservo::fixed::Fixed<F>> : GenericNumTraits<vservo::fixed::Fixed<F>> {
  using Real = vservo::fixed::Fixed<F>;
  using NonInteger = Real;
  using Literal = Real;
  using Nested = Real;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = 1,
    AddCost = 3,
    MulCost = 6
  };
  static constexpr Real epsilon() noexcept { return Real::ulp(); }
  static constexpr Real dummy_precision() noexcept { return Real::from_raw(64); }
  static constexpr Real highest() noexcept { return Real::max(); }
  static constexpr Real lowest() noexcept { return Real::lowest(); }
  static constexpr int digits10() noexcept { return 9; }
};

}  // namespace Eigen
