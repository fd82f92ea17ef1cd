// The bounded one-sided Jacobi SVD and the pseudo-inverse, for double and float: reconstruction,
// orthogonality, agreement with Eigen's JacobiSVD, rank and condition number of rank-deficient
// and ill-conditioned matrices, Moore–Penrose identities; the start from a previous V. Tolerances are multiples of the scalar's ε.
#include <catch2/catch.hpp>

#include <limits>
#include <random>

#include <Eigen/QR>
#include <Eigen/SVD>

#include "vservo/core/pseudo_inverse.hpp"

using namespace vservo;

namespace {

template <typename S>
Eigen::Matrix<S, 6, 6> random_matrix(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::Matrix<S, 6, 6> a;
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c) a(r, c) = static_cast<S>(u(rng));
  return a;
}

}  // namespace

TEMPLATE_TEST_CASE("jacobi_svd_reconstructs_and_orthogonalises", "[svd]", double, float) {
  using S = TestType;
  const S eps = Eigen::NumTraits<S>::epsilon();
  std::mt19937 rng(41);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Matrix<S, 6, 6> a = random_matrix<S>(rng);
    const auto svd = jacobi_svd(a);
    CHECK(svd.converged);
    CHECK(svd.sweeps <= 10);
    const Eigen::Matrix<S, 6, 6> rebuilt = svd.u * svd.sigma.asDiagonal() * svd.v.transpose();
    CHECK((rebuilt - a).cwiseAbs().maxCoeff() < S(50) * eps * svd.sigma(0));
    CHECK((svd.u.transpose() * svd.u - Eigen::Matrix<S, 6, 6>::Identity()).cwiseAbs().maxCoeff() < S(50) * eps);
    CHECK((svd.v.transpose() * svd.v - Eigen::Matrix<S, 6, 6>::Identity()).cwiseAbs().maxCoeff() < S(50) * eps);
    for (int k = 0; k + 1 < 6; ++k) CHECK(svd.sigma(k) >= svd.sigma(k + 1));
    const Eigen::JacobiSVD<Eigen::Matrix<S, 6, 6>> eigen_svd(a);
    CHECK((svd.sigma - eigen_svd.singularValues()).cwiseAbs().maxCoeff() < S(50) * eps * svd.sigma(0));
  }
}

TEMPLATE_TEST_CASE("pseudo_inverse_satisfies_moore_penrose_identities_at_every_rank", "[svd]", double, float) {
  using S = TestType;
  const S eps = Eigen::NumTraits<S>::epsilon();
  std::mt19937 rng(43);
  for (int rank = 1; rank <= 6; ++rank) {
    // A = B C with B 6×rank, C rank×6: rank exactly `rank`.
    Eigen::Matrix<S, 6, 6> b = random_matrix<S>(rng), c = random_matrix<S>(rng);
    b.rightCols(6 - rank).setZero();
    const Eigen::Matrix<S, 6, 6> a = b * c;
    const auto p = pseudo_inverse(a);
    INFO("rank " << rank);
    CHECK(p.converged);
    CHECK(p.rank == rank);
    if (rank < 6) CHECK(p.condition_number > S(1) / (S(100) * eps));
    const S scale = a.cwiseAbs().maxCoeff();
    CHECK((a * p.matrix * a - a).cwiseAbs().maxCoeff() < S(1000) * eps * scale);
    CHECK((p.matrix * a * p.matrix - p.matrix).cwiseAbs().maxCoeff() < S(1000) * eps * p.matrix.cwiseAbs().maxCoeff());
    const Eigen::Matrix<S, 6, 6> ap = a * p.matrix, pa = p.matrix * a;
    CHECK((ap - ap.transpose()).cwiseAbs().maxCoeff() < S(1000) * eps);
    CHECK((pa - pa.transpose()).cwiseAbs().maxCoeff() < S(1000) * eps);
  }
}

TEST_CASE("condition_number_of_a_diagonal_matrix_is_the_ratio_of_its_extremes", "[svd]") {
  Eigen::Matrix<double, 6, 6> a = Eigen::Matrix<double, 6, 6>::Zero();
  a.diagonal() << 3.0, -0.5, 2.0, 1.0, 0.25, 7.0;
  const auto p = pseudo_inverse(a);
  CHECK(p.rank == 6);
  CHECK(p.condition_number == Approx(28.0));
  CHECK((p.matrix * a - Eigen::Matrix<double, 6, 6>::Identity()).cwiseAbs().maxCoeff() < 1e-15);
}

TEST_CASE("pseudo_inverse_of_zero_has_rank_zero", "[svd]") {
  const auto p = pseudo_inverse(Eigen::Matrix<double, 6, 6>::Zero().eval());
  CHECK(p.rank == 0);
  CHECK(p.matrix.isZero());
  CHECK(std::isinf(p.condition_number));
}

TEST_CASE("jacobi_svd_handles_tall_matrices", "[svd]") {
  std::mt19937 rng(47);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::Matrix<double, 9, 4> a;
  for (int r = 0; r < 9; ++r)
    for (int c = 0; c < 4; ++c) a(r, c) = u(rng);
  const auto svd = jacobi_svd(a);
  CHECK((svd.u * svd.sigma.asDiagonal() * svd.v.transpose() - a).cwiseAbs().maxCoeff() < 1e-13);
}

TEST_CASE("jacobi_svd_converges_on_a_real_interaction_matrix_with_clustered_singular_values", "[svd]") {
  // Regression: L̂ = L(s) of the complex shape near convergence (control_law_test), whose singular
  // values 1.186, 1.127, 1.009, 1.000 are close; a stopping tolerance of one ε never converged.
  Eigen::Matrix<double, 6, 6> a;
  a << -1.0006992220636817, 0.00012466537202925689, -0.00080071562361754001, -0.00076511303811011672,
      -0.52212553393750472, -0.0077699764142730469, 0.00015568792004473463, -1.0005436527054548,
      0.00020235160760035016, 0.51070328947301169, 0.00076511303811011662, -0.011845244428038755,
      -0.010069584605040748, 0.0052890558092034143, -1.000142757805937, 0.01165496462140957, 0.017767866642058136, 0.0,
      0.24491205620736306, 0.085469291970014294, -0.002477796380934726, -0.27493714671721259, 0.082580749081153981,
      1.2612121789860668e-16, -0.050060316182157477, -0.013812299445766578, 0.0046053150431562342,
      -0.26782945651159684, 0.25559720209592585, -8.6042876174922647e-16, -0.0073901529801841002,
      0.071371535853949397, 0.0067142251148179719, 0.065235832442260527, 0.13327953393351025, -1.0000000000000002;
  const auto svd = jacobi_svd(a);
  CHECK(svd.converged);
  CHECK(svd.sweeps <= 10);
  CHECK((svd.u * svd.sigma.asDiagonal() * svd.v.transpose() - a).cwiseAbs().maxCoeff() < 1e-14);
}

TEMPLATE_TEST_CASE("jacobi_svd_converges_for_nearly_equal_singular_values", "[svd]", double, float) {
  // Q1 diag(1 + δ_k) Q2ᵀ with δ_k down to 100 ε: the hardest case for the stopping rule.
  using S = TestType;
  const S eps = Eigen::NumTraits<S>::epsilon();
  std::mt19937 rng(71);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::HouseholderQR<Eigen::Matrix<S, 6, 6>> q1(random_matrix<S>(rng)), q2(random_matrix<S>(rng));
    const Eigen::Matrix<S, 6, 6> u = q1.householderQ(), v = q2.householderQ();
    Eigen::Matrix<S, 6, 1> sigma;
    std::uniform_real_distribution<double> spread(0.0, 1.0);
    const double scale = std::pow(10.0, -2.0 - 12.0 * spread(rng));
    for (int k = 0; k < 6; ++k) sigma(k) = S(1) + static_cast<S>(std::max(scale * spread(rng), 100.0 * double(eps)));
    const Eigen::Matrix<S, 6, 6> a = u * sigma.asDiagonal() * v.transpose();
    const auto svd = jacobi_svd(a);
    INFO("trial " << trial << " spread " << scale);
    CHECK(svd.converged);
    CHECK((svd.u * svd.sigma.asDiagonal() * svd.v.transpose() - a).cwiseAbs().maxCoeff() < S(50) * eps);
  }
}

// The warm start: A' = A + a small step (an L̂ one control period later), decomposed from A's V:
// the singular values and the rebuild of the cold decomposition's accuracy, in a quarter fewer
// sweeps at least (floating point's stopping rule asks for a sweep without rotation at ε; in fixed
// point, whose floor is coarser, it is under half: fixed_core_test).
TEMPLATE_TEST_CASE("jacobi_svd_from_the_previous_steps_v_matches_the_cold_decomposition_in_fewer_sweeps", "[svd]",
                   double, float) {
  using S = TestType;
  const S eps = Eigen::NumTraits<S>::epsilon();
  std::mt19937 rng(43);
  std::normal_distribution<double> step(0.0, 1e-3);
  int cold_sweeps = 0, warm_sweeps = 0;
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Matrix<S, 6, 6> a = random_matrix<S>(rng);
    Eigen::Matrix<S, 6, 6> next = a;
    for (int k = 0; k < 36; ++k) next(k) += static_cast<S>(step(rng));
    const auto cold = jacobi_svd(next);
    const auto warm = jacobi_svd(next, jacobi_svd(a).v);
    REQUIRE(cold.converged);
    REQUIRE(warm.converged);
    cold_sweeps += cold.sweeps;
    warm_sweeps += warm.sweeps;
    CHECK(warm.sweeps <= 4);  // two to reach ε from 1e-3 (the convergence is quadratic), one to confirm
    CHECK((warm.sigma - cold.sigma).cwiseAbs().maxCoeff() < S(50) * eps * cold.sigma(0));
    CHECK((warm.u * warm.sigma.asDiagonal() * warm.v.transpose() - next).cwiseAbs().maxCoeff() < S(50) * eps * cold.sigma(0));
    CHECK((warm.v.transpose() * warm.v - Eigen::Matrix<S, 6, 6>::Identity()).cwiseAbs().maxCoeff() < S(50) * eps);
    CHECK((warm.u.transpose() * warm.u - Eigen::Matrix<S, 6, 6>::Identity()).cwiseAbs().maxCoeff() < S(50) * eps);
  }
  INFO("sweeps over 50 matrices: cold " << cold_sweeps << ", warm " << warm_sweeps);
  CHECK(4 * warm_sweeps < 3 * cold_sweeps);  // measured: double 200 against 311
}

// V carried from step to step picks up rounding; the start is made orthonormal before it is used,
// so a start that is off by 1e-3 still gives an orthogonal V.
TEMPLATE_TEST_CASE("jacobi_svd_orthonormalises_a_start_that_has_drifted", "[svd]", double, float) {
  using S = TestType;
  const S eps = Eigen::NumTraits<S>::epsilon();
  std::mt19937 rng(47);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Matrix<S, 6, 6> a = random_matrix<S>(rng);
    const Eigen::Matrix<S, 6, 6> drifted = jacobi_svd(a).v + S(1e-3) * random_matrix<S>(rng);
    const auto warm = jacobi_svd(a, drifted);
    REQUIRE(warm.converged);
    CHECK((warm.v.transpose() * warm.v - Eigen::Matrix<S, 6, 6>::Identity()).cwiseAbs().maxCoeff() < S(50) * eps);
    CHECK((warm.u * warm.sigma.asDiagonal() * warm.v.transpose() - a).cwiseAbs().maxCoeff() < S(50) * eps * warm.sigma(0));
  }
}

// A start with dependent columns (or none: zeros, non-finite) says nothing: the identity's result.
TEST_CASE("jacobi_svd_from_a_start_of_lower_rank_is_the_cold_decomposition", "[svd]") {
  std::mt19937 rng(53);
  const Eigen::Matrix<double, 6, 6> a = random_matrix<double>(rng);
  const auto cold = jacobi_svd(a);
  Eigen::Matrix<double, 6, 6> dependent = Eigen::Matrix<double, 6, 6>::Identity();
  dependent.col(3) = dependent.col(1);
  Eigen::Matrix<double, 6, 6> not_finite = Eigen::Matrix<double, 6, 6>::Identity();
  not_finite(2, 2) = std::numeric_limits<double>::quiet_NaN();
  for (const Eigen::Matrix<double, 6, 6>& start : {Eigen::Matrix<double, 6, 6>::Zero().eval(), dependent, not_finite}) {
    const auto warm = jacobi_svd(a, start);
    CHECK(warm.sweeps == cold.sweeps);
    CHECK(warm.sigma == cold.sigma);
    CHECK(warm.v == cold.v);
  }
}
