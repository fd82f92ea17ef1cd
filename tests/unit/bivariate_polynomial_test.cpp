// BivariatePolynomial: products against hand expansions, the truncation at degree 6, and the
// integral Σ c_ij m_ij against the moments it stands for.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "vservo/common/binomial.hpp"
#include "vservo/common/bivariate_polynomial.hpp"
#include "vservo/common/polygon_moments.hpp"

using namespace vservo;

namespace {

using Polynomial = BivariatePolynomial<double>;

double coefficient(const Polynomial& p, int i, int j) { return p.c[static_cast<std::size_t>(moment_index(i, j))]; }

Polynomial monomial(int i, int j) {
  Polynomial p = Polynomial::zero();
  p.c[static_cast<std::size_t>(moment_index(i, j))] = 1.0;
  p.degree = i + j;
  return p;
}

}  // namespace

TEST_CASE("linear_polynomial_stores_coefficients_at_moment_indices", "[polynomial]") {
  // a x + b y + c0 puts c0 at m00's slot, a at m10's, b at m01's, and nothing else.
  const Polynomial p = Polynomial::linear(2.0, -3.0, 0.5);
  CHECK(p.degree == 1);
  CHECK(coefficient(p, 0, 0) == 0.5);
  CHECK(coefficient(p, 1, 0) == 2.0);
  CHECK(coefficient(p, 0, 1) == -3.0);
  for (std::size_t k = 3; k < p.c.size(); ++k) CHECK(p.c[k] == 0.0);
  const Polynomial k = Polynomial::constant(7.0);
  CHECK(k.degree == 0);
  CHECK(coefficient(k, 0, 0) == 7.0);
}

TEST_CASE("product_of_two_quadratics_equals_hand_expansion", "[polynomial]") {
  // (1 + 2x − y)(3x + y/2 − 2) = −2 − x + (5/2) y + 6x² − 2xy − y²/2, and its square (degree 4,
  // still below the truncation) expanded independently term by term. Small integers and halves:
  // every product and sum is exact in binary, so the comparison is exact.
  const Polynomial p = Polynomial::linear(2.0, -1.0, 1.0);
  const Polynomial q = Polynomial::linear(3.0, 0.5, -2.0);
  const Polynomial r = p * q;
  CHECK(r.degree == 2);
  CHECK(coefficient(r, 0, 0) == -2.0);
  CHECK(coefficient(r, 1, 0) == -1.0);
  CHECK(coefficient(r, 0, 1) == 2.5);
  CHECK(coefficient(r, 2, 0) == 6.0);
  CHECK(coefficient(r, 1, 1) == -2.0);
  CHECK(coefficient(r, 0, 2) == -0.5);
  for (int n = 3; n <= kMaxMomentOrder; ++n) {
    for (int j = 0; j <= n; ++j) CHECK(coefficient(r, n - j, j) == 0.0);
  }

  // r² by the Cauchy product of the coefficient table written out above.
  const double t[3][3] = {{-2.0, 2.5, -0.5}, {-1.0, -2.0, 0.0}, {6.0, 0.0, 0.0}};  // t[i][j]: x^i y^j
  double expected[5][5] = {};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k)
        for (int l = 0; l < 3; ++l) expected[i + k][j + l] += t[i][j] * t[k][l];
  const Polynomial r2 = r * r;
  CHECK(r2.degree == 4);
  for_each_moment(4, [&](int i, int j, int) {
    INFO("x^" << i << " y^" << j);
    CHECK(coefficient(r2, i, j) == expected[i][j]);
  });
}

TEST_CASE("product_drops_terms_above_degree_six", "[polynomial]") {
  // (1 + x)^4 (1 + y)^4 = Σ C(4,i) C(4,j) x^i y^j over i, j <= 4: the terms with i + j <= 6 are
  // kept exactly (integers), those of degree 7 and 8 (x⁴y³, x³y⁴, x⁴y⁴) have no slot and are
  // dropped; the degree is capped at 6.
  Polynomial a = Polynomial::constant(1.0);
  Polynomial b = Polynomial::constant(1.0);
  for (int k = 0; k < 4; ++k) {
    a = a * Polynomial::linear(1.0, 0.0, 1.0);
    b = b * Polynomial::linear(0.0, 1.0, 1.0);
  }
  CHECK(a.degree == 4);
  const Polynomial r = a * b;
  CHECK(r.degree == kMaxMomentOrder);
  for_each_moment(kMaxMomentOrder, [&](int i, int j, int) {
    const double expected = (i <= 4 && j <= 4) ? static_cast<double>(binomial(4, i) * binomial(4, j)) : 0.0;
    INFO("x^" << i << " y^" << j);
    CHECK(coefficient(r, i, j) == expected);
  });

  // A product entirely of degree above 6 vanishes: x⁴ · y³.
  const Polynomial high = monomial(4, 0) * monomial(0, 3);
  CHECK(high.degree == kMaxMomentOrder);
  for (double v : high.c) CHECK(v == 0.0);
}

TEST_CASE("integral_of_monomial_is_the_moment", "[polynomial]") {
  // ∫ x^i y^j over a region is m_ij by definition; the moments are arbitrary values here (the
  // integral only reads them), distinct per slot so a wrong index shows.
  MomentSet<double> m;
  for (std::size_t k = 0; k < m.m.size(); ++k) m.m[k] = 1.0 + 0.37 * static_cast<double>(k * k);
  for_each_moment(kMaxMomentOrder, [&](int i, int j, int) {
    INFO("x^" << i << " y^" << j);
    CHECK(integral(monomial(i, j), m) == m(i, j));
  });
}

TEST_CASE("integral_of_product_matches_polygon_moments_of_expanded_integrand", "[polynomial]") {
  // ∫_T (x + 2y − 0.1)(0.5 − x)(y + 0.3) over a triangle, once as Σ c_ij m_ij of the product and once
  // by expanding the integrand by hand into monomials and summing their exact moments: equal to
  // rounding (terms of order 1e-2, relative 1e-13).
  const std::vector<double> x{0.0, 0.3, 0.1}, y{0.0, 0.05, 0.2};
  const MomentSet<double> m = polygon_moments(x.data(), y.data(), x.size());
  const Polynomial p =
      Polynomial::linear(1.0, 2.0, -0.1) * Polynomial::linear(-1.0, 0.0, 0.5) * Polynomial::linear(0.0, 1.0, 0.3);
  CHECK(p.degree == 3);
  // (x + 2y − 0.1)(0.5 − x) = −x² − 2xy + 0.6x + y − 0.05; times (y + 0.3):
  const double by_hand = -m(2, 1) - 0.3 * m(2, 0) - 2.0 * m(1, 2) - 0.6 * m(1, 1) + 0.6 * m(1, 1) + 0.18 * m(1, 0) +
                         m(0, 2) + 0.3 * m(0, 1) - 0.05 * m(0, 1) - 0.015 * m(0, 0);
  CHECK(integral(p, m) == Approx(by_hand).epsilon(1e-13));
}

TEST_CASE("multiplying_in_place_by_a_linear_factor_equals_the_product", "[polynomial]") {
  // multiply_by_linear overwrites from the highest degree down: it must give exactly what the
  // product with linear(a, b, c0) gives, including the truncation at degree 6, at every degree.
  Polynomial in_place = Polynomial::linear(0.3, -1.2, 0.7);
  Polynomial product = in_place;
  const double factors[][3] = {{1.5, 0.25, -0.5}, {-0.75, 2.0, 0.1}, {0.2, 0.0, 1.0}, {0.0, -0.4, 0.0}};
  for (int step = 0; step < 8; ++step) {
    const double* f = factors[step % 4];
    multiply_by_linear(in_place, f[0], f[1], f[2]);
    product = product * Polynomial::linear(f[0], f[1], f[2]);
    INFO("step " << step);
    CHECK(in_place.degree == product.degree);
    for (std::size_t k = 0; k < in_place.c.size(); ++k) CHECK(in_place.c[k] == Approx(product.c[k]).margin(1e-15));
  }
}
