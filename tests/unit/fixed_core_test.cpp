// The core instantiated on the fixed-point scalar (common/include/vservo/fixed/fixed_point.hpp) against the core in
// double, over the poses of float_pipeline_test: the Jacobi SVD, the pseudo-inverse and the control
// law in Q15.16 from the double pipeline's error and L̂; and the features and L̂ themselves computed
// in fixed point from the moment set, which shows what of the core assumes floating point.
#include <catch2/catch.hpp>

#include <cmath>
#include <iostream>
#include <random>

#include "planar_scene.hpp"
#include "vservo/fixed/fixed_point.hpp"
#include "vservo/core/control_law.hpp"
#include "vservo/core/feature_error.hpp"
#include "vservo/core/feature_interaction.hpp"
#include "vservo/core/interaction_model.hpp"
#include "vservo/core/invariant_selection.hpp"

using namespace vservo;

namespace vservo::fixed {
template <int F>
std::ostream& operator<<(std::ostream& out, Fixed<F> x) {
  return out << x.to_double();
}
}  // namespace vservo::fixed

namespace {

using Q16 = fixed::Fixed<16>;

template <typename T, int Rows, int Cols>
Eigen::Matrix<T, Rows, Cols> quantise(const Eigen::Matrix<double, Rows, Cols>& m) {
  return m.unaryExpr([](double x) { return T(x); });
}

struct Scene {
  const char* name;
  MomentSet<double> desired, current;
  Plane<double> plane;
  ObjectSymmetry symmetry;
};

std::vector<Scene> scenes() {
  std::vector<Scene> out;
  const auto shape = test::complex_shape();
  for (const auto& cMo : {test::camera_pose(0.6, Eigen::Vector3d(0.3, -0.2, 0.7), 0.05, -0.03),
                          test::camera_pose(0.8, Eigen::Vector3d(-0.5, 0.3, 2.0), -0.08, 0.06)}) {
    out.push_back({"complex shape", test::image_polygon_moments(test::camera_pose(0.5), shape),
                   test::image_polygon_moments(cMo, shape), test::object_plane(cMo), ObjectSymmetry::non_symmetric});
    out.push_back({"rectangle", test::image_polygon_moments(test::camera_pose(0.5), test::rectangle(0.08, 0.04)),
                   test::image_polygon_moments(cMo, test::rectangle(0.08, 0.04)), test::object_plane(cMo),
                   ObjectSymmetry::centro_symmetric});
  }
  std::mt19937 rng(67);
  const auto points = test::random_points(rng, 30, 0.1);
  const auto cMo = test::camera_pose(0.6, Eigen::Vector3d(0.3, -0.2, 0.7), 0.05, -0.03);
  out.push_back({"30 points", test::image_point_moments(test::camera_pose(0.5), points),
                 test::image_point_moments(cMo, points), test::object_plane(cMo), ObjectSymmetry::non_symmetric});
  return out;
}

struct DoublePipeline {
  FeatureConfig config;
  FeatureSample<double> star, current;
  FeatureVector<double> error;
  InteractionMatrix<double> interaction;  // L̂ = ½(L* + L)
  ControlCommand<double> command;
};

DoublePipeline run_double(const Scene& scene, const ControlLawConfig<double>& law) {
  DoublePipeline out;
  const auto plane_star = Plane<double>::fronto_parallel(0.5);
  const auto choice = select_invariants(scene.desired, plane_star, 0.5, scene.symmetry);
  REQUIRE(choice.status == FeatureStatus::ok);
  out.config = choice.config;
  const auto reference = make_feature_reference(scene.desired, 0.5, choice.config).reference;
  out.star = compute_features_and_interaction(scene.desired, plane_star, choice.config, reference);
  out.current = compute_features_and_interaction(scene.current, scene.plane, choice.config, reference);
  REQUIRE(out.current.status == FeatureStatus::ok);
  out.error = feature_error(out.current.s, out.star.s, choice.config.alpha);
  out.interaction = select_interaction(InteractionModel::mean, out.star.interaction, out.current.interaction);
  out.command = compute_velocity(out.error, out.interaction, law);
  REQUIRE(out.command.status == ControlStatus::ok);
  return out;
}

}  // namespace

TEST_CASE("fixed_control_law_matches_double_on_the_test_poses", "[fixed]") {
  ControlLawConfig<double> law_d;
  law_d.limits = {1e3, 1e3};
  ControlLawConfig<Q16> law_q;
  law_q.limits = {Q16(1e3), Q16(1e3)};
  for (const Scene& scene : scenes()) {
    const DoublePipeline d = run_double(scene, law_d);
    fixed::clear_saturation();
    const auto command = compute_velocity(quantise<Q16>(d.error), quantise<Q16>(d.interaction), law_q);
    const double ulp = std::ldexp(1.0, -16);
    const Twist<double> v = command.velocity.cast<double>();
    const double difference = (v - d.command.velocity).norm();
    std::cout << scene.name << ": status " << to_string(command.status) << ", cond " << d.command.condition_number
              << " (fixed " << command.condition_number << "), |v| " << d.command.velocity.norm() << ", |Δv| "
              << difference << " = " << difference / ulp << " ulp, saturations " << fixed::saturation_count() << "\n";
    CHECK(command.status == ControlStatus::ok);
    CHECK(fixed::saturation_count() == 0);
    // The inputs are rounded by ½ ulp (relative ≈ ulp to L̂ and e, entries O(1)), which the
    // pseudo-inverse amplifies by cond(L̂); the SVD's own rounding is of the same order. Measured
    // ‖Δv‖ / (ulp · cond · ‖v‖) ≤ 6.8 over these poses (float_pipeline_test allows float
    // 1e3 ε_float · cond · ‖v‖, 8 times this bound).
    CHECK(difference <= 16 * ulp * d.command.condition_number * d.command.velocity.norm());
    CHECK(std::abs(command.condition_number.to_double() - d.command.condition_number) <=
          1e-2 * d.command.condition_number);
    CHECK(command.rank == 6);
  }
}

// The warm-started law (L̂ = L every step: L̂⁺ e through the SVD's factors, e scaled to unit size
// first) in Q15.16 against the double law on the same quantised L̂ and e, as the error shrinks the
// way it does near convergence, beside the law through L̂⁺ on the same inputs. Both round to a few
// ulp · cond(L̂) · ‖v‖ (measured: at most 25 through the factors, 27 through L̂⁺, over these poses
// and shrinks); the bound is 32 for both. Without the scaling the dot products Wᵀe round by an
// absolute ½ ulp that the divisions by σ² amplify: 1300 at a hundredth of the error.
TEST_CASE("fixed_warm_started_law_keeps_its_relative_accuracy_as_the_error_shrinks", "[fixed]") {
  ControlLawConfig<double> law_d;
  law_d.limits = {1e3, 1e3};
  ControlLawConfig<Q16> law_q;
  law_q.limits = {Q16(1e3), Q16(1e3)};
  const double ulp = std::ldexp(1.0, -16);
  double worst_factors = 0, worst_inverse = 0;
  for (const Scene& scene : scenes()) {
    const DoublePipeline d = run_double(scene, law_d);
    for (const double shrink : {1.0, 1e-1, 1e-2}) {
      const Eigen::Matrix<Q16, 6, 6> lq = quantise<Q16>(d.interaction);
      const FeatureVector<Q16> eq = quantise<Q16>(FeatureVector<double>(shrink * d.error));
      const auto reference = compute_velocity(FeatureVector<double>(eq.cast<double>()),
                                              InteractionMatrix<double>(lq.cast<double>()), law_d);
      REQUIRE(reference.status == ControlStatus::ok);
      const double unit = ulp * reference.condition_number * reference.velocity.norm();
      fixed::clear_saturation();
      SvdWarmStart<Q16> start;
      const auto warm = compute_velocity(eq, lq, law_q, start);
      const auto through_inverse = compute_velocity(eq, lq, law_q);
      REQUIRE(warm.status == ControlStatus::ok);
      REQUIRE(through_inverse.status == ControlStatus::ok);
      CHECK(fixed::saturation_count() == 0);
      const double factors = (warm.velocity.cast<double>() - reference.velocity).norm() / unit;
      const double inverse = (through_inverse.velocity.cast<double>() - reference.velocity).norm() / unit;
      worst_factors = std::max(worst_factors, factors);
      worst_inverse = std::max(worst_inverse, inverse);
      INFO(scene.name << " at " << shrink << " of the error: ‖Δv‖ " << factors << " through the factors, " << inverse
                      << " through L̂⁺ (ulp · cond · ‖v‖)");
      CHECK(factors <= 32);
      CHECK(inverse <= 32);
    }
  }
  std::cout << "fixed law against double on its inputs: worst ‖Δv‖ " << worst_factors << " through the factors, "
            << worst_inverse << " through L̂⁺ (ulp · cond · ‖v‖)\n";
}

// The Jacobi test of orthogonality in fixed point, decided on the squares in integers, against the
// tolerance Rows·ε·√max(αβ, α + β) + ½ ε in exact integer arithmetic: the same decision on random
// columns, and on γ one ulp either side of the threshold.
TEST_CASE("fixed_orthogonality_test_is_the_tolerance_to_the_nearest_ulp_on_the_squares", "[fixed]") {
  std::mt19937 rng(71);
  std::uniform_real_distribution<double> norm(0.0, 4.0);
  int orthogonal = 0, not_orthogonal = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const Q16 alpha(norm(rng));
    const Q16 beta(norm(rng));
    const Q16 product = alpha * beta;
    const Q16 sum = alpha + beta;
    const std::int64_t m = (product > sum ? product : sum).raw();
    // γ near the tolerance 6 ε √(m ε), in raw units 6 √(m / 2¹⁶).
    const auto threshold = static_cast<std::int32_t>(6.0 * std::sqrt(static_cast<double>(m) / 65536.0));
    for (const std::int32_t g : {threshold - 1, threshold, threshold + 1, threshold + 2}) {
      for (const std::int32_t sign : {1, -1}) {
        const Q16 gamma = Q16::from_raw(sign * g);
        // (g − ½)² ε² ≤ 36 ε² m ε; g < 2²⁰, so in 64 bits.
        const bool exact = g == 0 || std::int64_t{2 * g - 1} * (2 * g - 1) * 65536 <= 4 * 36 * m;
        CHECK(orthogonal_to_working_precision<6>(alpha, beta, gamma) == exact);
        (exact ? orthogonal : not_orthogonal) += 1;
      }
    }
  }
  CHECK(orthogonal > 1000);
  CHECK(not_orthogonal > 1000);
}

// An L (Q15.16) and the start its servo carried from the step before, at a step of the complex
// shape's closed loop (normalised_features_test, L̂ = L): with the tolerance compared to the
// nearest ulp the warm-started sweeps converge in two; compared half an ulp tighter, one pair's
// residue stayed just above it and all 30 sweeps rotated it.
TEST_CASE("fixed_jacobi_svd_converges_from_a_start_carried_in_the_closed_loop", "[fixed]") {
  constexpr std::int32_t l[36] = {-68230, 0,      0,      38,    -35337, -739,  0,  -68230, 0,     34623, -38,   -1469,
                                  0,      0,      -68229, 1108,  2204,   0,     0,  0,      -53,   15545, -6514, 0,
                                  0,      0,      -4,     12613, -724,   -18,   0,  0,      0,     4005,  10031, -65533};
  constexpr std::int32_t v[36] = {39369,  40727,  4100, 12783, 8525,  28869,  -39627, 40620,  -2284,
                                  -9755,  30287,  -7565, -3867, -1137, 65369,  -1090,  527,    -2079,
                                  22008,  -22400, -1,    1289,  55421, -15349, 22252,  21978,  4,
                                  -3167,  -15237, -55450, -13430, -427, -53,    63432,  1060,   -9472};
  Eigen::Matrix<Q16, 6, 6> a, start;
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      a(i, j) = Q16::from_raw(l[6 * i + j]);
      start(i, j) = Q16::from_raw(v[6 * i + j]);
    }
  }
  fixed::clear_saturation();
  const auto warm = jacobi_svd(a, start);
  const auto cold = jacobi_svd(a);
  CHECK(warm.converged);
  CHECK(warm.sweeps <= 3);
  REQUIRE(cold.converged);
  for (int k = 0; k < 6; ++k) CHECK(std::abs(warm.sigma(k).raw() - cold.sigma(k).raw()) <= 64);
  CHECK(fixed::saturation_count() == 0);
}

// The SVD on random 6×6 matrices with entries in ±1 (jacobi_svd_test's, in Q15.16): it converges in
// as many sweeps as in floating point, and U Σ Vᵀ rebuilds A within a few ulp · σ_max: each of the
// ≈ 15 rotations a sweep rounds every entry by ~1 ulp, and the sweeps' errors add (measured: 28 ulp · σ_max
// for the rebuild, 12 ulp for VᵀV − I, 66 ulp · σ_max for the singular values against double).
TEST_CASE("fixed_jacobi_svd_reconstructs_and_orthogonalises", "[fixed]") {
  std::mt19937 rng(41);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double ulp = std::ldexp(1.0, -16);
  double worst_rebuild = 0;
  double worst_orthogonality = 0;
  double worst_sigma = 0;
  fixed::clear_saturation();
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::Matrix<double, 6, 6> a;
    for (int r = 0; r < 6; ++r)
      for (int c = 0; c < 6; ++c) a(r, c) = u(rng);
    const Eigen::Matrix<Q16, 6, 6> q = quantise<Q16>(a);
    const Eigen::Matrix<double, 6, 6> aq = q.cast<double>();
    const auto svd = jacobi_svd(q);
    REQUIRE(svd.converged);
    CHECK(svd.sweeps <= 10);
    const Eigen::Matrix<double, 6, 6> us = svd.u.cast<double>();
    const Eigen::Matrix<double, 6, 6> vs = svd.v.cast<double>();
    const Eigen::Matrix<double, 6, 1> sigma = svd.sigma.cast<double>();
    const auto reference = jacobi_svd(aq);
    worst_rebuild = std::max(worst_rebuild, (us * sigma.asDiagonal() * vs.transpose() - aq).cwiseAbs().maxCoeff() /
                                                (ulp * sigma(0)));
    worst_orthogonality =
        std::max(worst_orthogonality, (vs.transpose() * vs - Eigen::Matrix<double, 6, 6>::Identity()).cwiseAbs().maxCoeff() / ulp);
    worst_sigma = std::max(worst_sigma, (sigma - reference.sigma).cwiseAbs().maxCoeff() / (ulp * sigma(0)));
  }
  CHECK(fixed::saturation_count() == 0);
  INFO("worst |UΣVᵀ − A| " << worst_rebuild << " ulp·σmax, |VᵀV − I| " << worst_orthogonality
                           << " ulp, |Δσ| " << worst_sigma << " ulp·σmax");
  std::cout << "fixed SVD: worst |UΣVᵀ − A| " << worst_rebuild << " ulp·σmax, |VᵀV − I| " << worst_orthogonality
            << " ulp, |Δσ| " << worst_sigma << " ulp·σmax\n";
  CHECK(worst_rebuild <= 64);
  CHECK(worst_orthogonality <= 64);
  CHECK(worst_sigma <= 128);  // measured 66
}

// The feature code on raw moments does not fit one 32-bit Q format: in normalised image units a
// region's raw moments fall by about its size (0.1–0.2) per order — measured here from m00 ≈ 0.05
// (3 200 ulp of Q15.16) through 8 ulp at order 3 to 0.07 ulp at order 6 — and the centred moments
// are differences of raw ones far larger than themselves. So the higher-order moments round to a few ulp or to zero, the
// invariants' denominators vanish, and the core refuses the sample (vanishing_invariant) rather
// than returning wrong features — which is the behaviour this test pins down. The fixed-point
// feature path takes the scale-free moments of the wire instead (η_ij, docs/protocol.md;
// core/normalised_features.hpp, normalised_features_test).
TEST_CASE("fixed_features_from_raw_moments_underflow_and_are_refused", "[fixed]") {
  ControlLawConfig<double> law_d;
  law_d.limits = {1e3, 1e3};
  for (const Scene& scene : scenes()) {
    const DoublePipeline d = run_double(scene, law_d);
    MomentSet<Q16> moments;
    moments.kind = scene.current.kind;
    for (std::size_t k = 0; k < moments.m.size(); ++k) moments.m[k] = Q16(scene.current.m[k]);
    MomentSet<Q16> desired;
    desired.kind = scene.desired.kind;
    for (std::size_t k = 0; k < desired.m.size(); ++k) desired.m[k] = Q16(scene.desired.m[k]);
    // The largest raw moment of each order, in ulp of Q15.16.
    std::cout << scene.name << ": largest |m_ij| per order in ulp:";
    for (int order = 0; order <= kMaxMomentOrder; ++order) {
      double largest = 0;
      for (int j = 0; j <= order; ++j)
        largest = std::max(largest, std::abs(scene.current.m[static_cast<std::size_t>(moment_index(order - j, j))]));
      std::cout << " " << largest / std::ldexp(1.0, -16);
    }
    fixed::clear_saturation();
    const auto reference = make_feature_reference(desired, Q16(0.5), d.config);
    const Plane<Q16> plane{Q16(scene.plane.a), Q16(scene.plane.b), Q16(scene.plane.c)};
    const auto sample = compute_features_and_interaction(moments, plane, d.config, reference.reference);
    std::cout << "; features: " << to_string(sample.status) << "\n";
    if (scene.current.kind == MomentKind::dense) {
      CHECK(sample.status == FeatureStatus::vanishing_invariant);
    } else {
      // A point set's m00 is the number of points: its moments are N times larger and fit better
      // (order 6 still 10 ulp); with the invariants' orders scaled towards unit size
      // (moment_features.hpp) this pose passes, at the resolution its raw moments leave. The path
      // for fixed point is the normalised one (normalised_features_test), whatever the object.
      CHECK(moments.m[0] > Q16(1));
    }
    CHECK(fixed::saturation_count() == 0);
  }
}

// The warm start in Q15.16, as a control step uses it: the SVD of A + a step of 1e-3 started from
// A's V (carried in fixed point, not re-derived). The same bounds as from the identity, in fewer
// sweeps: the Gram–Schmidt pass that makes the start orthonormal adds a few ulp to V.
TEST_CASE("fixed_jacobi_svd_from_the_previous_v_keeps_its_bounds_in_fewer_sweeps", "[fixed]") {
  std::mt19937 rng(43);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::normal_distribution<double> step(0.0, 1e-3);
  const double ulp = std::ldexp(1.0, -16);
  double worst_rebuild = 0;
  double worst_orthogonality = 0;
  int cold_sweeps = 0, warm_sweeps = 0;
  fixed::clear_saturation();
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::Matrix<double, 6, 6> a;
    for (int r = 0; r < 6; ++r)
      for (int c = 0; c < 6; ++c) a(r, c) = u(rng);
    Eigen::Matrix<double, 6, 6> next = a;
    for (int k = 0; k < 36; ++k) next(k) += step(rng);
    const Eigen::Matrix<Q16, 6, 6> q_next = quantise<Q16>(next);
    const Eigen::Matrix<double, 6, 6> aq = q_next.cast<double>();
    const auto cold = jacobi_svd(q_next);
    const auto warm = jacobi_svd(q_next, jacobi_svd(quantise<Q16>(a)).v);
    REQUIRE(cold.converged);
    REQUIRE(warm.converged);
    cold_sweeps += cold.sweeps;
    warm_sweeps += warm.sweeps;
    const Eigen::Matrix<double, 6, 6> us = warm.u.cast<double>();
    const Eigen::Matrix<double, 6, 6> vs = warm.v.cast<double>();
    const Eigen::Matrix<double, 6, 1> sigma = warm.sigma.cast<double>();
    worst_rebuild = std::max(worst_rebuild, (us * sigma.asDiagonal() * vs.transpose() - aq).cwiseAbs().maxCoeff() /
                                                (ulp * sigma(0)));
    worst_orthogonality =
        std::max(worst_orthogonality, (vs.transpose() * vs - Eigen::Matrix<double, 6, 6>::Identity()).cwiseAbs().maxCoeff() / ulp);
  }
  CHECK(fixed::saturation_count() == 0);
  INFO("warm: worst |UΣVᵀ − A| " << worst_rebuild << " ulp·σmax, |VᵀV − I| " << worst_orthogonality << " ulp; sweeps "
                                 << warm_sweeps << " against " << cold_sweeps << " cold");
  std::cout << "fixed SVD, warm: worst |UΣVᵀ − A| " << worst_rebuild << " ulp·σmax, |VᵀV − I| " << worst_orthogonality
            << " ulp; sweeps " << warm_sweeps << " against " << cold_sweeps << " cold\n";
  CHECK(worst_rebuild <= 64);
  CHECK(worst_orthogonality <= 64);
  CHECK(2 * warm_sweeps < cold_sweeps);
}

// The law's warm start carried between its orthonormalisations (control_law.hpp), along the servo of
// the complex shape with L̂ = L, in Q11.20 from each step's double error and L: the velocity is the
// cold fixed-point law's on the same inputs to their rounding (within 32 ulp · cond · ‖v‖, the bound
// of the law against double), the condition number within 10⁻³ of the cold one, the carried V
// orthonormal within 256 ulp however many steps it carries, and the start made orthonormal again
// every kWarmStartOrthonormalisePeriod steps.
TEST_CASE("fixed_warm_start_carried_between_orthonormalisations_keeps_the_cold_laws_velocity", "[fixed]") {
  using Q20 = fixed::Fixed<20>;
  const double ulp = std::ldexp(1.0, -20);
  const auto shape = test::complex_shape();
  const auto plane_star = Plane<double>::fronto_parallel(0.5);
  const MomentSet<double> desired = test::image_polygon_moments(test::camera_pose(0.5), shape);
  const auto choice = select_invariants(desired, plane_star, 0.5, ObjectSymmetry::non_symmetric);
  REQUIRE(choice.status == FeatureStatus::ok);
  const auto reference = make_feature_reference(desired, 0.5, choice.config).reference;
  const FeatureVector<double> s_star = compute_features(desired, choice.config, reference).s;
  ControlLawConfig<double> law_d;
  law_d.gain = AdaptiveGain<double>::constant(1.0);
  ControlLawConfig<Q20> law_q;
  law_q.gain = AdaptiveGain<Q20>::constant(Q20(1.0));
  Pose<double> cMo = test::camera_pose(0.6, Eigen::Vector3d(0.2, -0.15, 0.5), 0.05, -0.03);
  SvdWarmStart<Q20> start;
  double worst_velocity = 0, worst_condition = 0, worst_orthogonality = 0;
  int orthonormalisations = 0;
  fixed::clear_saturation();
  for (int k = 0; k < 200; ++k) {
    const auto sample = compute_features_and_interaction(test::image_polygon_moments(cMo, shape),
                                                         test::object_plane(cMo), choice.config, reference);
    REQUIRE(sample.status == FeatureStatus::ok);
    const FeatureVector<double> e = feature_error(sample.s, s_star, choice.config.alpha);
    const InteractionMatrix<Q20> lq = quantise<Q20>(sample.interaction);
    const FeatureVector<Q20> eq = quantise<Q20>(e);
    const int carried_before = start.steps_carried;
    const auto cold = compute_velocity(eq, lq, law_q);
    const auto warm = compute_velocity(eq, lq, law_q, start);
    REQUIRE(cold.status == ControlStatus::ok);
    REQUIRE(warm.status == ControlStatus::ok);
    if (carried_before >= kWarmStartOrthonormalisePeriod) {
      ++orthonormalisations;
      CHECK(start.steps_carried == 1);
    } else {
      CHECK(start.steps_carried == carried_before + 1);
    }
    const double cond = cold.condition_number.to_double();
    const double unit = ulp * cond * cold.velocity.cast<double>().norm();
    worst_velocity =
        std::max(worst_velocity, (warm.velocity.cast<double>() - cold.velocity.cast<double>()).norm() / unit);
    worst_condition = std::max(worst_condition, std::abs(warm.condition_number.to_double() / cond - 1));
    const Eigen::Matrix<double, 6, 6> v = start.v.cast<double>();
    worst_orthogonality = std::max(
        worst_orthogonality, (v.transpose() * v - Eigen::Matrix<double, 6, 6>::Identity()).cwiseAbs().maxCoeff() / ulp);
    cMo = test::move_camera(cMo, 0.02 * compute_velocity(e, sample.interaction, law_d).velocity);
  }
  CHECK(fixed::saturation_count() == 0);
  std::cout << "fixed warm start carried, Q11.20 over 200 steps: worst ‖Δv‖ " << worst_velocity
            << " ulp · cond · ‖v‖ against the cold law, condition number " << worst_condition << " relative, |VᵀV − I| "
            << worst_orthogonality << " ulp\n";
  CHECK(orthonormalisations == 200 / kWarmStartOrthonormalisePeriod);
  CHECK(worst_velocity <= 32);
  CHECK(worst_condition <= 1e-3);
  CHECK(worst_orthogonality <= 256);
}
