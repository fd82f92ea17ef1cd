// The fixed-point SVD's rotation at 30 fraction bits (core/fine_rotation.hpp): its c and s are
// cos θ and sin θ of the Jacobi angle tan 2θ = 2γ/(β − α) within 2⁻²⁸ where the series is taken
// and within the scalar's rounding where the closed form is; and it makes a pair orthogonal where
// the rotation rounded to the scalar's ulp overshoots back and forth for ever.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "vservo/core/fine_rotation.hpp"
#include "vservo/core/jacobi_svd.hpp"
#include "vservo/fixed/fixed_point.hpp"

using namespace vservo;

namespace {

using Q16 = fixed::Fixed<16>;
using Q20 = fixed::Fixed<20>;

// θ of the smaller root, |θ| ≤ π/4, from the stored operands in double.
double jacobi_angle(double alpha, double beta, double gamma) {
  if (beta == alpha) return gamma > 0 ? M_PI / 4 : -M_PI / 4;
  return 0.5 * std::atan(2 * gamma / (beta - alpha));
}

template <typename S>
void check_against_the_angle(std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> norm(0.0, 4.0);
  std::uniform_real_distribution<double> exponent(0.0, 1.0);
  const double ulp = std::ldexp(1.0, -S::kFractionBits);
  int series = 0, closed = 0;
  double worst_series = 0, worst_closed = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const S alpha(norm(rng));
    const S beta(norm(rng));
    // |γ| ≤ √(αβ) (Cauchy–Schwarz), log-uniform from one ulp.
    const double bound = std::sqrt(alpha.to_double() * beta.to_double());
    if (bound < 2 * ulp) continue;
    const double magnitude = ulp * std::pow(bound / ulp, exponent(rng));
    const S gamma((trial % 2 == 0 ? 1 : -1) * magnitude);
    if (gamma == S(0)) continue;
    const double theta = jacobi_angle(alpha.to_double(), beta.to_double(), gamma.to_double());
    const FineRotation r = fine_jacobi_rotation(alpha, beta, gamma, jacobi_rotation<S>);
    const double c = std::ldexp(static_cast<double>(r.c), -kFineRotationBits);
    const double s = std::ldexp(static_cast<double>(r.s), -kFineRotationBits);
    const double error = std::max(std::abs(c - std::cos(theta)), std::abs(s - std::sin(theta)));
    const bool small = 32 * std::abs(gamma.raw()) <= std::abs(std::int64_t{beta.raw()} - alpha.raw());
    if (small) {
      ++series;
      worst_series = std::max(worst_series, error);
    } else {
      ++closed;
      worst_closed = std::max(worst_closed, error / ulp);
    }
  }
  INFO("worst: series " << worst_series / std::ldexp(1.0, -30) << " · 2⁻³⁰ over " << series << ", closed form "
                        << worst_closed << " ulp over " << closed);
  CHECK(series > 5000);
  CHECK(closed > 2000);
  CHECK(worst_series <= std::ldexp(1.0, -28));
  // Two divisions, two square roots and a product, each within ½ ulp, the derivatives of t and c
  // in τ or ζ at most 1: a few ulp.
  CHECK(worst_closed <= 4);
}

// Columns p = (25.5, 0, …), q = (x, 0.95, 0, …) in Q15.16 with x one ulp-scale entry that leaves
// γ = 25.5 x near −460 ulp: α/β ≈ 720, the pair of a 30-point set's ½(L* + L) (fixed_core_test)
// whose needed angle, 6 ε √(β/α) at the tolerance, is a fifth of an ulp.
Eigen::Matrix<Q16, 6, 2> lopsided_pair() {
  Eigen::Matrix<Q16, 6, 2> m = Eigen::Matrix<Q16, 6, 2>::Zero();
  m(0, 0) = Q16(25.5);
  m(0, 1) = Q16::from_raw(-18);
  m(1, 1) = Q16(0.95);
  return m;
}

template <typename Rotate>
bool orthogonal_after(Eigen::Matrix<Q16, 6, 2> m, int rotations, Rotate rotate) {
  for (int k = 0; k < rotations; ++k) {
    const Q16 alpha = column_squared_norm(m, 0);
    const Q16 beta = column_squared_norm(m, 1);
    const Q16 gamma = column_dot(m, 0, m, 1);
    if (orthogonal_to_working_precision<6>(alpha, beta, gamma)) return true;
    rotate(m, alpha, beta, gamma);
  }
  return orthogonal_to_working_precision<6>(column_squared_norm(m, 0), column_squared_norm(m, 1),
                                            column_dot(m, 0, m, 1));
}

}  // namespace

TEST_CASE("the_fine_rotation_is_the_cosine_and_sine_of_the_jacobi_angle", "[fixed][svd]") {
  SECTION("Q11.20") { check_against_the_angle<Q20>(7); }
  SECTION("Q15.16") { check_against_the_angle<Q16>(11); }
}

TEST_CASE("a_rotation_rounded_to_the_scalars_ulp_overshoots_where_the_fine_one_makes_the_pair_orthogonal",
          "[fixed][svd]") {
  fixed::clear_saturation();
  const Eigen::Matrix<Q16, 6, 2> m = lopsided_pair();
  REQUIRE_FALSE(orthogonal_after(m, 0, [](auto&, Q16, Q16, Q16) {}));
  const bool coarse = orthogonal_after(m, 20, [](Eigen::Matrix<Q16, 6, 2>& x, Q16 a, Q16 b, Q16 g) {
    const PlaneRotation<Q16> r = jacobi_rotation(a, b, g);
    rotate_columns(x, 0, 1, r.c, r.s);
  });
  const bool fine = orthogonal_after(m, 1, [](Eigen::Matrix<Q16, 6, 2>& x, Q16 a, Q16 b, Q16 g) {
    rotate_columns_fine(x, 0, 1, fine_jacobi_rotation(a, b, g, jacobi_rotation<Q16>));
  });
  CHECK_FALSE(coarse);
  CHECK(fine);
  const auto svd = jacobi_svd(m);
  CHECK(svd.converged);
  CHECK(svd.sweeps <= 2);
  CHECK(fixed::saturation_count() == 0);
}
