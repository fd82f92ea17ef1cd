// fixed::ProductSum (fixed/product_sum.hpp): a sum of products of Q11.20 values rounded once to
// nearest, ties away from zero — against an exact oracle on the 64-bit raw products —, exact when
// only partial sums leave 64 bits, and clamped to its side and counted when the sum does.
#include <catch2/catch.hpp>

#include <cstdint>
#include <random>

#include "vservo/fixed/product_sum.hpp"

using namespace vservo;

namespace {

using Q20 = fixed::Fixed<20>;
constexpr std::int64_t kOne = std::int64_t{1} << 20;

// The exact sum of raw products (Q40) rounded to Q20 by its remainder against half an ulp.
Q20 rounded_once(std::int64_t exact) {
  const std::int64_t magnitude = exact < 0 ? -exact : exact;
  std::int64_t quotient = magnitude / kOne;
  if (2 * (magnitude % kOne) >= kOne) ++quotient;
  return Q20::from_raw(exact < 0 ? -quotient : quotient);
}

}  // namespace

TEST_CASE("a_product_sum_is_the_exact_sum_of_products_rounded_once") {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> entry(-8.0, 8.0);
  fixed::clear_saturation();
  int differs_from_rounding_each_product = 0;
  for (int trial = 0; trial < 500; ++trial) {
    fixed::ProductSum<Q20> sum;
    std::int64_t exact = 0;
    Q20 term_by_term(0);
    for (int k = 0; k < 12; ++k) {
      const Q20 a(entry(rng));
      const Q20 b(entry(rng));
      if (k % 3 == 2) {
        sum.subtract(a, b);
        exact -= std::int64_t{a.raw()} * b.raw();
        term_by_term -= a * b;
      } else {
        sum.add(a, b);
        exact += std::int64_t{a.raw()} * b.raw();
        term_by_term += a * b;
      }
    }
    const Q20 c(entry(rng));
    sum.add(c);
    exact += std::int64_t{c.raw()} * kOne;
    term_by_term += c;
    CHECK(sum.value() == rounded_once(exact));
    if (!(sum.value() == term_by_term)) ++differs_from_rounding_each_product;
  }
  CHECK(fixed::saturation_count() == 0);
  // Twelve rounded products are off by a few ulp as often as not: the test sees the difference.
  CHECK(differs_from_rounding_each_product > 100);
}

TEST_CASE("a_product_sum_rounds_its_ties_away_from_zero") {
  // 2⁻¹⁰ · 2⁻¹¹ = 2⁻²¹: exactly half an ulp of Q11.20.
  const Q20 a = Q20::from_raw(1 << 10);
  const Q20 b = Q20::from_raw(1 << 9);
  fixed::ProductSum<Q20> positive;
  positive.add(a, b);
  CHECK(positive.value() == Q20::ulp());  // exactly ½ ulp: away from zero
  fixed::ProductSum<Q20> negative;
  negative.subtract(a, b);
  CHECK(negative.value() == -Q20::ulp());
}

TEST_CASE("a_product_sum_beyond_64_bits_is_clamped_to_its_side_and_counted") {
  for (const bool positive : {true, false}) {
    fixed::clear_saturation();
    fixed::ProductSum<Q20> sum;
    // Each product ≈ 2⁶²: three go beyond 2⁶³; one back towards 0 leaves the sum beyond.
    const Q20 side = positive ? Q20::max() : Q20::lowest();
    for (int k = 0; k < 3; ++k) sum.add(side, Q20::max());
    sum.subtract(side, Q20::max());
    CHECK(sum.value() == (positive ? Q20::max() : Q20::lowest()));
    CHECK(fixed::saturation_count() == 1);
  }
}

TEST_CASE("a_product_sum_whose_partial_sums_leave_64_bits_is_exact_when_the_sum_is_in_range") {
  fixed::clear_saturation();
  fixed::ProductSum<Q20> sum;
  sum.add(Q20::max(), Q20::max());
  sum.add(Q20::max(), Q20::max());  // ≈ 2⁶³: past the top
  sum.subtract(Q20::max(), Q20::max());
  sum.subtract(Q20::max(), Q20::max());
  sum.add(Q20(0.75), Q20(-0.5));
  CHECK(sum.value() == Q20(-0.375));
  CHECK(fixed::saturation_count() == 0);
}

TEST_CASE("a_product_sum_in_64_bits_but_beyond_the_format_is_clamped_and_counted") {
  fixed::clear_saturation();
  fixed::ProductSum<Q20> sum;
  sum.add(Q20(1500.0), Q20(2.0));
  CHECK(sum.value() == Q20::max());
  CHECK(fixed::saturation_count() == 1);
}
