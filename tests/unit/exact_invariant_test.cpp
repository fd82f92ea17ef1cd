// The fixed-point invariants' values are the exact ratios of their polynomials rounded once: on
// random centred moments of the sizes the features give them (after the per-order scaling towards
// unit size), exact_invariant is the double evaluation of the same ratio within the division's
// ½ ulp and the shift's (½ + ½|r|) 2⁻²⁹; the invariants that mix orders are not taken, nor a
// vanishing denominator.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "vservo/core/exact_invariant.hpp"

using namespace vservo;
using Q20 = fixed::Fixed<20>;

namespace {

MomentArray<Q20> random_centred_moments(std::mt19937& random) {
  std::uniform_real_distribution<double> value(-1.5, 1.5);
  MomentArray<Q20> mu{};
  for (auto& m : mu) m = Q20(value(random));
  mu[static_cast<std::size_t>(moment_index(2, 0))] = Q20(std::abs(value(random)) + 0.5);  // a spread
  mu[static_cast<std::size_t>(moment_index(0, 2))] = Q20(std::abs(value(random)) + 0.5);
  return mu;
}

MomentArray<double> as_double(const MomentArray<Q20>& mu) {
  MomentArray<double> d{};
  for (std::size_t k = 0; k < mu.size(); ++k) d[k] = mu[k].to_double();
  return d;
}

}  // namespace

TEST_CASE("exact_invariants_are_the_ratio_of_their_polynomials_rounded_once") {
  std::mt19937 random(20261224);
  const Invariant kinds[] = {Invariant::c1, Invariant::c2, Invariant::c3, Invariant::c4, Invariant::c5, Invariant::c6,
                             Invariant::c7, Invariant::c8, Invariant::c9, Invariant::c10, Invariant::px};
  const double ulp = Q20::ulp().to_double();
  int compared = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const MomentArray<Q20> mu = random_centred_moments(random);
    const MomentArray<double> mu_d = as_double(mu);
    for (Invariant kind : kinds) {
      const Ratio<double> r = invariant_ratio(kind, mu_d, 1.0);
      const double ratio = r.numerator / r.denominator;
      if (!(std::abs(ratio) < 2000.0)) continue;  // beyond Q11.20's range: refused, below
      const ExactInvariant<Q20> exact = exact_invariant(kind, mu, Q20(1));
      INFO(invariant_name(kind) << ": double " << ratio << ", exact " << exact.value.to_double());
      REQUIRE(exact.ok);
      // The shift leaves the denominator d' ≥ 2^29 and each of n', d' within ½ of N, D · 2^-shift:
      // n'/d' is within (½ + ½|r|) / 2^29 of N/D; then the division's ½ ulp.
      CHECK(std::abs(exact.value.to_double() - ratio) <= 0.5 * ulp + std::ldexp(0.5 + 0.5 * std::abs(ratio), -29) + 1e-12);
      ++compared;
    }
  }
  CHECK(compared > 2000 * 10);
}

TEST_CASE("exact_invariants_refuse_mixed_orders_a_vanishing_denominator_and_the_out_of_range") {
  std::mt19937 random(7);
  MomentArray<Q20> mu = random_centred_moments(random);
  for (Invariant kind : {Invariant::sx, Invariant::sy, Invariant::py}) CHECK_FALSE(exact_invariant(kind, mu, Q20(1)).ok);
  for (int j = 0; j <= 3; ++j) mu[static_cast<std::size_t>(moment_index(3 - j, j))] = Q20(0);  // no third order
  CHECK_FALSE(exact_invariant(Invariant::c3, mu, Q20(1)).ok);
  // c2 = |μ30 − 3μ12 + i(3μ21 − μ03)|² / |μ30 + μ12 + i(μ21 + μ03)|² with the denominator tiny.
  mu[static_cast<std::size_t>(moment_index(3, 0))] = Q20(1);
  mu[static_cast<std::size_t>(moment_index(1, 2))] = Q20(-1) + Q20::ulp();
  CHECK_FALSE(exact_invariant(Invariant::c2, mu, Q20(1)).ok);  // 16 / 2⁻⁴⁰: far beyond 2048
}
