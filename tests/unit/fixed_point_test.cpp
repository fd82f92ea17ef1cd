// The fixed-point scalar (common/include/vservo/fixed/fixed_point.hpp) against long double on the same stored operands:
// correctly rounded +, −, ×, ÷, conversion and sqrt (≤ ½ ulp), the stated bounds of the integer
// atan2, sin, cos and exp, saturation with the counter instead of wraparound, identities, and
// fixed-size Eigen products against double. Q15.16 (the controller's format) and Q7.24 (the
// moments' format) through the same tests. Seeded, so every run draws the same operands.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <ostream>
#include <random>
#include <type_traits>

#include <Eigen/Core>

#include "vservo/fixed/fixed_point.hpp"

using vservo::fixed::Fixed;

// For Catch's messages and Eigen's printing (the firmware header has no streams).
namespace vservo::fixed {
template <int F>
std::ostream& operator<<(std::ostream& out, Fixed<F> x) {
  return out << x.to_double();
}
}  // namespace vservo::fixed

namespace {

using Q16 = Fixed<16>;
using Q24 = Fixed<24>;

template <typename T>
long double exact(T x) {
  return static_cast<long double>(x.raw()) / static_cast<long double>(T::kOne);
}

template <typename T>
long double ulp() {
  return 1.0L / static_cast<long double>(T::kOne);
}

// Raw values spread over every magnitude (uniform in the exponent, random sign): a uniform draw of
// the raw would almost never give small values.
template <typename T>
T random_fixed(std::mt19937_64& rng, int max_bits = 31) {
  std::uniform_int_distribution<int> bits(0, max_bits);
  const int b = bits(rng);
  const std::uint64_t limit = b >= 31 ? static_cast<std::uint64_t>(T::kRawMax) : (std::uint64_t{1} << b);
  std::uniform_int_distribution<std::uint64_t> magnitude(0, limit);
  const auto m = static_cast<std::int64_t>(magnitude(rng));
  return T::from_raw((rng() & 1U) != 0 ? -m : m);
}

// The counter's change over one expression.
struct SaturationProbe {
  std::uint32_t before = vservo::fixed::saturation_count();
  std::uint32_t added() const { return vservo::fixed::saturation_count() - before; }
};

}  // namespace

// As int and float: default-initialised storage (Eigen's, a Jet's) costs no stores, and value
// initialisation, Fixed{}, is zero.
TEMPLATE_TEST_CASE("fixed_is_trivially_default_constructible_and_value_initialised_to_zero", "[fixed]", Q16, Q24) {
  STATIC_REQUIRE(std::is_trivially_default_constructible_v<TestType>);
  STATIC_REQUIRE(std::is_trivially_copyable_v<TestType>);
  const TestType value_initialised{};
  CHECK(value_initialised.raw() == 0);
  const Eigen::Matrix<TestType, 6, 1> zero = Eigen::Matrix<TestType, 6, 1>::Zero();
  for (int k = 0; k < 6; ++k) CHECK(zero(k).raw() == 0);
}

TEMPLATE_TEST_CASE("conversion_from_double_rounds_to_nearest_within_half_ulp", "[fixed]", Q16, Q24) {
  using T = TestType;
  std::mt19937_64 rng(1);
  const double range = T::max().to_double();
  std::uniform_real_distribution<double> u(-range, range);
  std::uniform_real_distribution<double> small(-4.0, 4.0);
  long double worst = 0;
  const SaturationProbe probe;
  for (int k = 0; k < 200000; ++k) {
    const double d = (k % 2 == 0) ? u(rng) : small(rng);
    const T x(d);
    const long double error = std::fabs(exact(x) - static_cast<long double>(d));
    worst = std::max(worst, error / ulp<T>());
    REQUIRE(error <= ulp<T>() / 2);
  }
  CHECK(probe.added() == 0);
  // Ties go away from zero, symmetric about 0.
  CHECK(T(0.5 / static_cast<double>(T::kOne)).raw() == 1);
  CHECK(T(-0.5 / static_cast<double>(T::kOne)).raw() == -1);
  // Just below a tie rounds down (a truncated x + ½ would round it up: the sum rounds to 1).
  CHECK(T(std::nextafter(0.5, 0.0) / static_cast<double>(T::kOne)).raw() == 0);
  CHECK(T(-std::nextafter(0.5, 0.0) / static_cast<double>(T::kOne)).raw() == 0);
  // Every stored value goes to double and back unchanged (F + 31 bits ≤ 53).
  for (int k = 0; k < 10000; ++k) {
    const T x = random_fixed<T>(rng);
    CHECK(T(x.to_double()) == x);
    CHECK(static_cast<double>(x) == x.to_double());
  }
  CHECK(static_cast<int>(T(2.75)) == 2);
  CHECK(static_cast<int>(T(-2.75)) == -2);
  CHECK(T(3).to_double() == 3.0);
  CHECK(T(-7).to_double() == -7.0);
  INFO("worst conversion error " << static_cast<double>(worst) << " ulp");
  CHECK(worst <= 0.5L);
}

TEMPLATE_TEST_CASE("addition_and_subtraction_are_exact_within_the_range", "[fixed]", Q16, Q24) {
  using T = TestType;
  std::mt19937_64 rng(2);
  const SaturationProbe probe;
  for (int k = 0; k < 200000; ++k) {
    const T a = random_fixed<T>(rng, 30);
    const T b = random_fixed<T>(rng, 30);
    REQUIRE(exact(a + b) == exact(a) + exact(b));
    REQUIRE(exact(a - b) == exact(a) - exact(b));
    REQUIRE(exact(-a) == -exact(a));
  }
  CHECK(probe.added() == 0);
}

TEMPLATE_TEST_CASE("multiplication_is_correctly_rounded", "[fixed]", Q16, Q24) {
  using T = TestType;
  std::mt19937_64 rng(3);
  const long double limit = exact(T::max());
  long double worst = 0;
  int tested = 0;
  const SaturationProbe probe;
  while (tested < 200000) {
    const T a = random_fixed<T>(rng);
    const T b = random_fixed<T>(rng);
    const long double product = exact(a) * exact(b);  // exact: 62 bits in long double's 64
    if (std::fabs(product) > limit) continue;
    ++tested;
    const long double error = std::fabs(exact(a * b) - product);
    worst = std::max(worst, error / ulp<T>());
    REQUIRE(error <= ulp<T>() / 2);
    REQUIRE(a * b == b * a);
    REQUIRE((-a) * b == -(a * b));
  }
  CHECK(probe.added() == 0);
  INFO("worst product error " << static_cast<double>(worst) << " ulp");
  CHECK(worst <= 0.5L);
}

TEMPLATE_TEST_CASE("division_is_correctly_rounded", "[fixed]", Q16, Q24) {
  using T = TestType;
  std::mt19937_64 rng(4);
  const long double limit = exact(T::max());
  long double worst = 0;
  int tested = 0;
  const SaturationProbe probe;
  while (tested < 200000) {
    const T a = random_fixed<T>(rng);
    const T b = random_fixed<T>(rng);
    if (b == T(0)) continue;
    // long double's quotient is within 2⁻⁶⁴ relative of the exact one: far below the ½ ulp tested.
    const long double quotient = exact(a) / exact(b);
    if (std::fabs(quotient) > limit) continue;
    ++tested;
    const long double error = std::fabs(exact(a / b) - quotient);
    worst = std::max(worst, error / ulp<T>());
    REQUIRE(error <= ulp<T>() / 2 * (1 + 1e-9L));
    REQUIRE((-a) / b == -(a / b));
  }
  CHECK(probe.added() == 0);
  INFO("worst quotient error " << static_cast<double>(worst) << " ulp");
}

TEMPLATE_TEST_CASE("overflow_saturates_and_counts_instead_of_wrapping", "[fixed]", Q16, Q24) {
  using T = TestType;
  const T top = T::max();
  const T bottom = T::lowest();
  const T one(1);
  vservo::fixed::clear_saturation();
  CHECK(vservo::fixed::saturation_count() == 0);

  CHECK(top + T::ulp() == top);
  CHECK(vservo::fixed::saturation_count() == 1);
  CHECK(bottom - T::ulp() == bottom);
  CHECK(top * T(2) == top);
  CHECK(top * T(-2) == bottom);
  CHECK(bottom * bottom == top);
  CHECK(top / T::ulp() == top);
  CHECK(bottom / T::ulp() == bottom);
  CHECK(vservo::fixed::saturation_count() == 7);

  // Division by zero: ±max, and 0/0 is 0; counted each time.
  CHECK(one / T(0) == top);
  CHECK(-one / T(0) == bottom);
  CHECK(T(0) / T(0) == T(0));
  CHECK(vservo::fixed::saturation_count() == 10);

  // Conversions beyond the range, NaN, and the square root of a negative number.
  CHECK(T(1e12) == top);
  CHECK(T(-1e12) == bottom);
  CHECK(T(std::numeric_limits<double>::infinity()) == top);
  CHECK(T(std::numeric_limits<double>::quiet_NaN()) == T(0));
  CHECK(T(std::int64_t{1} << 40) == top);
  CHECK(T(std::uint64_t{1} << 40) == top);
  CHECK(sqrt(-one) == T(0));
  CHECK(vservo::fixed::saturation_count() == 17);

  // The range is symmetric: negation and abs of the extremes never overflow (and never count).
  CHECK(-bottom == top);
  CHECK(abs(bottom) == top);
  CHECK(T::from_raw(std::numeric_limits<std::int32_t>::min()) == bottom);  // clamped, counted
  CHECK(vservo::fixed::saturation_count() == 18);

  // A sum that would wrap keeps its sign.
  std::mt19937_64 rng(5);
  for (int k = 0; k < 10000; ++k) {
    const T a = random_fixed<T>(rng);
    const T b = random_fixed<T>(rng);
    const long double sum = exact(a) + exact(b);
    if (sum > exact(top)) CHECK(a + b == top);
    if (sum < exact(bottom)) CHECK(a + b == bottom);
  }
  vservo::fixed::clear_saturation();
  CHECK(vservo::fixed::saturation_count() == 0);
}

TEMPLATE_TEST_CASE("sqrt_is_correctly_rounded_over_the_whole_range", "[fixed]", Q16, Q24) {
  using T = TestType;
  std::mt19937_64 rng(6);
  long double worst = 0;
  const SaturationProbe probe;
  for (int k = 0; k < 200000; ++k) {
    const T x = abs(random_fixed<T>(rng));
    // The exact root of the stored value; long double's sqrt is correctly rounded to 64 bits.
    const long double root = std::sqrt(exact(x));
    const long double error = std::fabs(exact(sqrt(x)) - root);
    worst = std::max(worst, error / ulp<T>());
    REQUIRE(error <= ulp<T>() / 2 * (1 + 1e-9L));
  }
  // Exhaustively over the first 2¹⁶ raw values, where the relative steps are largest.
  for (std::int64_t raw = 0; raw < 65536; ++raw) {
    const T x = T::from_raw(raw);
    REQUIRE(std::fabs(exact(sqrt(x)) - std::sqrt(exact(x))) <= ulp<T>() / 2 * (1 + 1e-9L));
  }
  CHECK(probe.added() == 0);
  INFO("worst sqrt error " << static_cast<double>(worst) << " ulp");
  CHECK(sqrt(T(4)) == T(2));
  CHECK(sqrt(T(0)) == T(0));
  CHECK(std::fabs(exact(sqrt(T::max())) - std::sqrt(exact(T::max()))) <= ulp<T>() / 2);
}

// ⌊√u⌋ of the integer kernel, through each of its three paths (one word, two words below 2⁵⁶, the
// 64-bit digits above): u and u ± 1 at every power of two and every square, and random u of every
// bit length, against r² ≤ u < (r + 1)².
TEST_CASE("integer_sqrt_is_the_floor_of_the_root_at_every_bit_length", "[fixed]") {
  using vservo::fixed::detail::isqrt;
  const auto is_floor_root = [](std::uint64_t u) {
    const std::uint64_t r = isqrt(u);
    // (r + 1)² is 2⁶⁴ at the largest root, beyond every u.
    return r <= 0xFFFFFFFFu && r * r <= u && (r == 0xFFFFFFFFu || (r + 1) * (r + 1) > u);
  };
  CHECK(isqrt(0) == 0);
  CHECK(isqrt(std::numeric_limits<std::uint64_t>::max()) == 0xFFFFFFFFu);
  for (unsigned e = 1; e < 64; ++e) {
    const std::uint64_t p = std::uint64_t{1} << e;
    const std::uint64_t q = std::uint64_t{1} << (e / 2);
    for (const std::uint64_t u : {p - 1, p, p + 1, q * q - 1, q * q + 1}) REQUIRE(is_floor_root(u));
  }
  std::mt19937_64 rng(11);
  for (unsigned bits = 1; bits <= 64; ++bits) {
    for (int k = 0; k < 4000; ++k) {
      const std::uint64_t u = bits == 64 ? rng() : rng() >> (64 - bits);
      REQUIRE(is_floor_root(u));
      const std::uint64_t r = isqrt(u);
      if (r < 0xFFFFFFFFu) REQUIRE(is_floor_root(r * r));
    }
  }
}

// The 64-by-32 division in two 32-bit ones against the 64-bit division, quotient and remainder: at
// every divisor bit length and every quotient bit length (the estimated digits' corrections happen
// most with a divisor whose high half is small against its low half), and at the edges of its
// domain n < 2³² d.
TEST_CASE("narrow_division_is_the_exact_quotient_and_remainder_wherever_the_quotient_fits_a_word", "[fixed]") {
  using vservo::fixed::detail::divide_narrow;
  const auto is_exact = [](std::uint64_t n, std::uint32_t d) {
    const auto r = divide_narrow(n, d);
    return r.quotient == n / d && r.remainder == n % d;
  };
  for (const std::uint32_t d :
       {1U, 2U, 3U, 0xFFFFU, 0x10000U, 0x10001U, 0x7FFFFFFFU, 0x80000000U, 0x80008000U, 0xFFFF0001U, 0xFFFFFFFFU}) {
    const std::uint64_t top = (std::uint64_t{d} << 32U) - 1;  // the largest n: quotient 2³² − 1
    for (const std::uint64_t n : {std::uint64_t{0}, std::uint64_t{d} - 1, std::uint64_t{d}, top, top - d, top / 2}) {
      INFO("n " << n << " d " << d);
      REQUIRE(is_exact(n, d));
    }
  }
  std::mt19937_64 rng(13);
  for (unsigned divisor_bits = 1; divisor_bits <= 32; ++divisor_bits) {
    for (unsigned quotient_bits = 1; quotient_bits <= 32; ++quotient_bits) {
      for (int k = 0; k < 300; ++k) {
        const auto d =
            static_cast<std::uint32_t>((rng() >> (64 - divisor_bits)) | (std::uint64_t{1} << (divisor_bits - 1)));
        const std::uint64_t q = rng() >> (64 - quotient_bits);
        const std::uint64_t n = q * d + rng() % d;  // q < 2³², remainder < d: n < 2³² d
        INFO("n " << n << " d " << d);
        REQUIRE(is_exact(n, d));
      }
    }
  }
}

// Error bound of the CORDIC atan2 (fixed_point.hpp, detail::atan2_q30): ≤ 48 · 2⁻³⁰ ≈ 4.5e-8 rad
// before the final rounding to F bits, which adds ½ ulp. For Q15.16 that is 0.503 ulp, for Q7.24 1.25.
TEMPLATE_TEST_CASE("atan2_is_within_its_stated_bound_in_every_quadrant", "[fixed]", Q16, Q24) {
  using T = TestType;
  std::mt19937_64 rng(7);
  const long double bound = ulp<T>() / 2 + 48.0L / (1LL << 30);
  long double worst = 0;
  const SaturationProbe probe;
  for (int k = 0; k < 200000; ++k) {
    const T y = random_fixed<T>(rng);
    const T x = random_fixed<T>(rng);
    const long double reference = std::atan2(exact(y), exact(x));
    const long double error = std::fabs(exact(atan2(y, x)) - reference);
    worst = std::max(worst, error);
    REQUIRE(error <= bound);
  }
  // The axes and the diagonals, exactly where atan2 is exact.
  const T one(1);
  const T zero(0);
  CHECK(atan2(zero, one) == zero);
  CHECK(std::fabs(exact(atan2(one, zero)) - std::acos(0.0L)) <= bound);
  CHECK(std::fabs(exact(atan2(zero, -one)) - 2 * std::acos(0.0L)) <= bound);  // +π, as std::atan2(+0, −1)
  CHECK(std::fabs(exact(atan2(-one, zero)) + std::acos(0.0L)) <= bound);
  CHECK(std::fabs(exact(atan2(-one, -one)) + 3 * std::atan(1.0L)) <= bound);
  CHECK(atan2(zero, zero) == zero);
  // The smallest and the largest operands.
  CHECK(std::fabs(exact(atan2(T::ulp(), T::max())) - std::atan2(exact(T::ulp()), exact(T::max()))) <= bound);
  CHECK(std::fabs(exact(atan2(T::max(), T::ulp())) - std::acos(0.0L)) <= bound);
  CHECK(probe.added() == 0);
  INFO("worst atan2 error " << static_cast<double>(worst) << " rad = " << static_cast<double>(worst / ulp<T>())
                            << " ulp, bound " << static_cast<double>(bound / ulp<T>()) << " ulp");
  CHECK(worst <= bound);
}

// Bound of the CORDIC sin and cos (detail::sincos_q30): ≤ 36 · 2⁻³⁰ ≈ 3.4e-8 plus 0.15 · 2⁻³⁰ per
// turn the reduction removes (|x| / 2π of them), plus ½ ulp.
TEMPLATE_TEST_CASE("sin_and_cos_are_within_their_stated_bound", "[fixed]", Q16, Q24) {
  using T = TestType;
  std::mt19937_64 rng(8);
  // Q7.24 holds angles to ±128 rad; Q15.16 is tested over ±1000 rad (many turns of the reduction).
  const double range = T::kFractionBits == 16 ? 1000.0 : 120.0;
  std::uniform_real_distribution<double> u(-range, range);
  std::uniform_real_distribution<double> near(-7.0, 7.0);
  const long double turns = range / (2 * 3.14159265358979);
  const long double bound = ulp<T>() / 2 + (36.0L + 0.15L * turns) / (1LL << 30);
  long double worst = 0;
  const SaturationProbe probe;
  for (int k = 0; k < 200000; ++k) {
    const T x(k % 2 == 0 ? u(rng) : near(rng));
    const long double s_error = std::fabs(exact(sin(x)) - std::sin(exact(x)));
    const long double c_error = std::fabs(exact(cos(x)) - std::cos(exact(x)));
    worst = std::max({worst, s_error, c_error});
    REQUIRE(s_error <= bound);
    REQUIRE(c_error <= bound);
  }
  CHECK(probe.added() == 0);
  CHECK(sin(T(0)) == T(0));
  CHECK(cos(T(0)) == T(1));
  INFO("worst sin/cos error " << static_cast<double>(worst) << " = " << static_cast<double>(worst / ulp<T>())
                              << " ulp, bound " << static_cast<double>(bound / ulp<T>()) << " ulp");
  CHECK(worst <= bound);
}

// exp (fixed_point.hpp): ½ ulp + 1e-8 exp(x) from the Q30 kernel; beyond the range it saturates.
// log (fixed_point.hpp): ½ ulp + 2⁻²⁶ over every positive magnitude, from one ulp to the largest
// value; exp undoes it; no logarithm of zero or a negative value (the lowest value, counted).
TEMPLATE_TEST_CASE("log_is_within_its_stated_bound_and_refuses_non_positive_values", "[fixed]", Q16, Fixed<20>, Q24) {
  using T = TestType;
  std::mt19937_64 rng(10);
  long double worst = 0;
  const SaturationProbe probe;
  for (int k = 0; k < 200000; ++k) {
    T x = random_fixed<T>(rng);
    if (x.raw() < 0) x = -x;
    if (x.raw() == 0) x = T::ulp();
    const long double error = std::fabs(exact(log(x)) - std::log(exact(x)));
    worst = std::max(worst, error - ulp<T>() / 2);
    REQUIRE(error <= ulp<T>() / 2 + std::ldexp(1.0L, -26));
  }
  CHECK(probe.added() == 0);
  CHECK(log(T(1)) == T(0));
  CHECK(std::fabs(exact(exp(log(T(3.25)))) - 3.25L) <= 8 * ulp<T>());
  CHECK(log(T(0)) == T::lowest());
  CHECK(log(T(-2)) == T::lowest());
  CHECK(probe.added() == 2);
  INFO("worst log error beyond ½ ulp: " << static_cast<double>(worst));
  CHECK(worst <= std::ldexp(1.0L, -26));
}

TEMPLATE_TEST_CASE("exp_is_within_its_stated_bound_and_saturates_beyond_the_range", "[fixed]", Q16, Q24) {
  using T = TestType;
  std::mt19937_64 rng(9);
  const double top = std::log(T::max().to_double());
  std::uniform_real_distribution<double> u(-20.0, top - 1e-3);
  long double worst = 0;
  const SaturationProbe probe;
  for (int k = 0; k < 200000; ++k) {
    const T x(u(rng));
    const long double reference = std::exp(exact(x));
    const long double error = std::fabs(exact(exp(x)) - reference);
    worst = std::max(worst, (error - ulp<T>() / 2) / reference);
    REQUIRE(error <= ulp<T>() / 2 + 1e-8L * reference);
  }
  CHECK(probe.added() == 0);
  CHECK(exp(T(0)) == T(1));
  CHECK(exp(T(-40)) == T(0));  // underflow rounds to 0, not counted
  CHECK(probe.added() == 0);
  CHECK(exp(T(top + 0.01)) == T::max());
  CHECK(probe.added() == 1);
  INFO("worst exp error beyond ½ ulp, relative to exp(x): " << static_cast<double>(worst));
  CHECK(worst <= 1e-8L);
}

TEMPLATE_TEST_CASE("identities_hold_exactly_or_within_one_ulp", "[fixed]", Q16, Q24) {
  using T = TestType;
  std::mt19937_64 rng(10);
  const T one(1);
  const T zero(0);
  const SaturationProbe probe;
  for (int k = 0; k < 100000; ++k) {
    const T x = random_fixed<T>(rng);
    REQUIRE(x * one == x);
    REQUIRE(x / one == x);
    REQUIRE(x + zero == x);
    REQUIRE(x - x == zero);
    REQUIRE(-(-x) == x);
    REQUIRE(abs(x) >= zero);
    REQUIRE((x < zero) == (exact(x) < 0));
    REQUIRE(std::max(x, zero) == (x > zero ? x : zero));
    // sqrt(x²) = |x| within one ulp for ½ ≤ |x| (and x² in range): x² is rounded by ≤ ½ ulp, which
    // moves its root by ≤ ulp / (4|x|) ≤ ½ ulp, and the root's own rounding adds ½ ulp. Below ½
    // the squaring loses resolution that no root can restore.
    const T small = random_fixed<T>(rng, (31 + T::kFractionBits) / 2 - 1);
    const T square = small * small;
    if (abs(small) >= T(0.5)) REQUIRE(std::fabs(exact(sqrt(square)) - exact(abs(small))) <= ulp<T>());
    // x / y · y = x within |y| / 2 ulp + ½ ulp (the quotient's rounding, scaled back).
    const T y = random_fixed<T>(rng, T::kFractionBits + 2);
    if (y != zero && std::fabs(exact(x) / exact(y)) < exact(T::max()) / 2) {
      REQUIRE(std::fabs(exact((x / y) * y) - exact(x)) <= ulp<T>() * (std::fabs(exact(y)) / 2 + 0.5L) + ulp<T>() / 2);
    }
  }
  CHECK(probe.added() == 0);
}

TEST_CASE("numeric_traits_describe_the_format", "[fixed]") {
  static_assert(Eigen::NumTraits<Q16>::IsComplex == 0);
  static_assert(Eigen::NumTraits<Q16>::IsInteger == 0);
  static_assert(Eigen::NumTraits<Q16>::RequireInitialization == 1);
  static_assert(std::numeric_limits<Q16>::is_specialized);
  static_assert(!std::numeric_limits<Q16>::has_infinity);
  CHECK(Eigen::NumTraits<Q16>::epsilon().to_double() == std::ldexp(1.0, -16));
  CHECK(Eigen::NumTraits<Q24>::epsilon().to_double() == std::ldexp(1.0, -24));
  CHECK(Eigen::NumTraits<Q16>::highest() == Q16::max());
  CHECK(Eigen::NumTraits<Q16>::lowest() == -Q16::max());
  CHECK(std::numeric_limits<Q16>::epsilon() == Q16::ulp());
  // No infinity: its stand-in is the largest value, so `cond <= bound` still refuses it.
  CHECK(std::numeric_limits<Q16>::infinity() == Q16::max());
  CHECK(Eigen::NumTraits<Q16>::dummy_precision().to_double() < 1e-3);
  CHECK(Q16(32767.5).to_double() == 32767.5);
  CHECK(Q24(-127.25).to_double() == -127.25);
}

// 6×6 products, transposes and norms against double on the same (quantised) entries. Bound of an
// entry of A B: six products each rounded by ≤ ½ ulp, sums exact: ≤ 3 ulp. Of ‖v‖: the squared norm
// within 3 ulp, its root within ½ ulp + 3 ulp / (2 ‖v‖).
TEMPLATE_TEST_CASE("eigen_products_of_fixed_matrices_agree_with_double", "[fixed][eigen]", Q16, Q24) {
  using T = TestType;
  using Matrix = Eigen::Matrix<T, 6, 6>;
  using Vector = Eigen::Matrix<T, 6, 1>;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double step = static_cast<double>(ulp<T>());
  double worst_product = 0;
  double worst_norm = 0;
  const SaturationProbe probe;
  for (int trial = 0; trial < 200; ++trial) {
    Matrix a;
    Matrix b;
    Vector v;
    for (int r = 0; r < 6; ++r) {
      v(r) = T(u(rng));
      for (int c = 0; c < 6; ++c) {
        a(r, c) = T(u(rng));
        b(r, c) = T(u(rng));
      }
    }
    const Eigen::Matrix<double, 6, 6> ad = a.template cast<double>();
    const Eigen::Matrix<double, 6, 6> bd = b.template cast<double>();
    const Eigen::Matrix<double, 6, 1> vd = v.template cast<double>();

    const Matrix ab = a * b;
    const Matrix atb = a.transpose() * b;
    const Vector av = a * v;
    const double product_error = std::max({(ab.template cast<double>() - ad * bd).cwiseAbs().maxCoeff(),
                                           (atb.template cast<double>() - ad.transpose() * bd).cwiseAbs().maxCoeff(),
                                           (av.template cast<double>() - ad * vd).cwiseAbs().maxCoeff()});
    worst_product = std::max(worst_product, product_error / step);
    REQUIRE(product_error <= 3 * step);

    const double norm_error = std::fabs(v.norm().to_double() - vd.norm());
    worst_norm = std::max(worst_norm, norm_error / step);
    REQUIRE(norm_error <= step / 2 + 3 * step / (2 * vd.norm()) + 1e-12);
    REQUIRE(std::fabs(v.dot(v).to_double() - vd.dot(vd)) <= 3 * step);
    REQUIRE(v.squaredNorm() == v.dot(v));
    REQUIRE((a * Matrix::Identity()) == a);
    REQUIRE(a.transpose().transpose() == a);
    REQUIRE(v.cwiseAbs().maxCoeff().to_double() == vd.cwiseAbs().maxCoeff());
  }
  CHECK(probe.added() == 0);
  INFO("worst product entry " << worst_product << " ulp, worst norm " << worst_norm << " ulp");
  CHECK(worst_product <= 3.0);
}
