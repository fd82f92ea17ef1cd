// WideInteger is exact where it is valid and says so where it is not: against the host's 128-bit
// integers on random sums and products of the sizes the invariants build (up to four 32-bit raw
// values), at the signs' and carries' edges, and at the limit of its 126 bits.
#include <catch2/catch.hpp>

#include <cstdint>
#include <random>

#include "vservo/fixed/wide_integer.hpp"

using vservo::fixed::WideInteger;

namespace {

__extension__ typedef __int128 Int128;
__extension__ typedef unsigned __int128 Uint128;

// The same sign and the same magnitude, word for word.
bool same(const WideInteger& w, Int128 v) {
  const bool negative = v < 0;
  const Uint128 magnitude = negative ? Uint128(0) - static_cast<Uint128>(v) : static_cast<Uint128>(v);
  return w.valid() && w.negative() == negative && w.magnitude_high() == static_cast<std::uint64_t>(magnitude >> 64) &&
         w.magnitude_low() == static_cast<std::uint64_t>(magnitude);
}

}  // namespace

TEST_CASE("wide_integer_sums_and_products_are_the_exact_ones") {
  std::mt19937_64 random(20261224);
  // 31 bits of magnitude: the term below stays under 2^126 (3 · 2^121), and within the host's Int128.
  std::uniform_int_distribution<std::int64_t> raw(-(std::int64_t{1} << 30) + 1, (std::int64_t{1} << 30) - 1);
  for (int trial = 0; trial < 20000; ++trial) {
    const std::int64_t a = raw(random), b = raw(random), c = raw(random), d = raw(random);
    const WideInteger wa(a), wb(b), wc(c), wd(d);
    // A degree-4 polynomial's terms, as invariant_ratio writes them: ((k a) b) (c + d) a, a b − c d, ...
    const Int128 product = Int128{a} * b * (Int128{c} + d) * a;
    const WideInteger w_product = WideInteger(3) * wa * wb * (wc + wd) * wa;
    CHECK(same(w_product, 3 * product));
    CHECK(same(wa * wb - wc * wd, Int128{a} * b - Int128{c} * d));
    CHECK(same(-(wa * wb) + wc * wd * wa * wb, -Int128{a} * b + Int128{c} * d * a * b));
  }
}

TEST_CASE("wide_integer_rounds_its_shift_to_nearest_half_away_from_zero") {
  bool fits = false;
  CHECK(WideInteger(5).shifted_right_rounded(1, fits) == 3);  // 2.5 → 3
  CHECK(fits);
  CHECK(WideInteger(-5).shifted_right_rounded(1, fits) == -3);
  CHECK(WideInteger(7).shifted_right_rounded(2, fits) == 2);  // 1.75 → 2
  CHECK(WideInteger(-6).shifted_right_rounded(2, fits) == -2);  // −1.5 → −2
  CHECK(WideInteger(1).shifted_right_rounded(3, fits) == 0);
  const WideInteger big = WideInteger(std::int64_t{1} << 40) * WideInteger(std::int64_t{3} << 40);  // 3 · 2^80
  CHECK(big.shifted_right_rounded(80, fits) == 3);
  CHECK(fits);
  CHECK(big.bit_length() == 82);
  big.shifted_right_rounded(10, fits);  // 3 · 2^70 does not fit 63 bits
  CHECK_FALSE(fits);
}

TEST_CASE("wide_integer_is_invalid_past_126_bits_and_stays_so") {
  const WideInteger two_62(std::int64_t{1} << 62);
  const WideInteger two_124 = two_62 * two_62;
  CHECK(two_124.valid());
  CHECK(two_124.bit_length() == 125);
  CHECK((two_124 + two_124 + two_124).valid());   // 3 · 2^124 < 2^126
  CHECK_FALSE((two_124 * WideInteger(4)).valid());  // 2^126
  CHECK_FALSE((two_124 * two_124).valid());
  const WideInteger lost = two_124 * two_124;
  CHECK_FALSE((lost - lost).valid());
  CHECK_FALSE((lost * WideInteger(0)).valid());
  bool fits = true;
  CHECK(lost.shifted_right_rounded(100, fits) == 0);
  CHECK_FALSE(fits);
}

TEST_CASE("wide_integer_signs_cancel_to_zero_and_the_smallest_int64_is_exact") {
  const WideInteger a(123456789);
  const WideInteger zero = a - a;
  CHECK(zero.valid());
  CHECK(zero.is_zero());
  CHECK_FALSE(zero.negative());
  CHECK_FALSE((-zero).negative());
  const WideInteger smallest(INT64_MIN);
  CHECK(same(smallest * WideInteger(INT64_MIN + 1), Int128{INT64_MIN} * (INT64_MIN + 1)));  // 2^126 − 2^63
  CHECK_FALSE((smallest * smallest).valid());  // 2^126: the limit
  CHECK(same(smallest + WideInteger(1), Int128{INT64_MIN} + 1));
}
