// The fixed-point invariants' exact interaction rows are the quotient rule on their exact
// polynomials, rounded three times: on random centred moments and random derivatives of the sizes
// the features give them, exact_invariant_row is the double Jets' derivative of the same ratio
// within the bound of its roundings — each of ∂N/D and ∂D/D within the division's ½ ulp and the
// shift's (½ + ½|q|) 2⁻²⁹ (exact_invariant_test's), c's own error times |∂D/D|, and the product's
// ½ ulp. The invariants that mix orders are refused, as is a vanishing denominator.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "vservo/core/exact_invariant_row.hpp"

using namespace vservo;
using Q20 = fixed::Fixed<20>;
using QJet = Jet<Q20, 6>;
using DJet = Jet<double, 6>;

namespace {

MomentArray<QJet> random_moment_jets(std::mt19937& random) {
  std::uniform_real_distribution<double> value(-1.5, 1.5);
  MomentArray<QJet> mu{};
  for (auto& m : mu) {
    m.a = Q20(value(random));
    for (int j = 0; j < 6; ++j) m.v(j) = Q20(value(random));
  }
  mu[static_cast<std::size_t>(moment_index(2, 0))].a = Q20(std::abs(value(random)) + 0.5);  // a spread
  mu[static_cast<std::size_t>(moment_index(0, 2))].a = Q20(std::abs(value(random)) + 0.5);
  return mu;
}

DJet as_double(const QJet& x) {
  DJet d;
  d.a = x.a.to_double();
  for (int j = 0; j < 6; ++j) d.v(j) = x.v(j).to_double();
  return d;
}

MomentArray<DJet> as_double(const MomentArray<QJet>& mu) {
  MomentArray<DJet> d{};
  for (std::size_t k = 0; k < mu.size(); ++k) d[k] = as_double(mu[k]);
  return d;
}

MomentArray<Q20> values(const MomentArray<QJet>& mu) {
  MomentArray<Q20> v{};
  for (std::size_t k = 0; k < mu.size(); ++k) v[k] = mu[k].a;
  return v;
}

// A quotient of two exact integers shifted alike to a 30-bit denominator, then divided rounded.
double quotient_error(double q, double ulp) { return 0.5 * ulp + std::ldexp(0.5 + 0.5 * std::abs(q), -29); }

}  // namespace

TEST_CASE("exact_invariant_rows_are_the_quotient_rule_on_their_exact_polynomials") {
  std::mt19937 random(20261225);
  const Invariant kinds[] = {Invariant::c1, Invariant::c2, Invariant::c3, Invariant::c4,  Invariant::c5, Invariant::c6,
                             Invariant::c7, Invariant::c8, Invariant::c9, Invariant::c10, Invariant::px};
  const double ulp = Q20::ulp().to_double();
  const QJet m00(1);
  int compared = 0;
  for (int trial = 0; trial < 500; ++trial) {
    const MomentArray<QJet> mu = random_moment_jets(random);
    const MomentArray<DJet> mu_d = as_double(mu);
    for (Invariant kind : kinds) {
      const Ratio<DJet> r = invariant_ratio(kind, mu_d, DJet(1));
      const double c = r.numerator.a / r.denominator.a;
      const Eigen::Matrix<double, 6, 1> numerator_part = r.numerator.v / r.denominator.a;
      const Eigen::Matrix<double, 6, 1> denominator_part = r.denominator.v / r.denominator.a;
      // Beyond Q11.20's range (with room for the product): refused, below.
      if (!(std::abs(c) < 1000.0) || !(numerator_part.cwiseAbs().maxCoeff() < 1000.0) ||
          !(denominator_part.cwiseAbs().maxCoeff() < 1000.0) ||
          !(std::abs(c) * denominator_part.cwiseAbs().maxCoeff() < 1000.0)) {
        continue;
      }
      const ExactInvariant<Q20> value = exact_invariant(kind, values(mu), m00.a);
      REQUIRE(value.ok);
      const ExactInvariantRow<Q20, 6> row = exact_invariant_row(kind, mu, m00, value.value);
      REQUIRE(row.ok);
      const double c_error = std::abs(value.value.to_double() - c);
      for (int j = 0; j < 6; ++j) {
        const double expected = numerator_part(j) - c * denominator_part(j);
        const double bound = quotient_error(numerator_part(j), ulp) +
                             std::abs(c) * quotient_error(denominator_part(j), ulp) +
                             c_error * std::abs(denominator_part(j)) + 0.5 * ulp + 1e-12;
        INFO(invariant_name(kind) << " row " << j << ": double " << expected << ", exact " << row.row(j).to_double());
        CHECK(std::abs(row.row(j).to_double() - expected) <= bound);
      }
      ++compared;
    }
  }
  CHECK(compared > 500 * 8);
}

TEST_CASE("exact_invariant_rows_refuse_mixed_orders_and_a_vanishing_denominator") {
  std::mt19937 random(7);
  MomentArray<QJet> mu = random_moment_jets(random);
  const QJet m00(1);
  for (Invariant kind : {Invariant::sx, Invariant::sy, Invariant::py}) {
    CHECK_FALSE(exact_invariant_row(kind, mu, m00, Q20(0)).ok);
  }
  for (int j = 0; j <= 3; ++j) mu[static_cast<std::size_t>(moment_index(3 - j, j))] = QJet(0);  // no third order
  CHECK_FALSE(exact_invariant_row(Invariant::c3, mu, m00, Q20(0)).ok);
}
