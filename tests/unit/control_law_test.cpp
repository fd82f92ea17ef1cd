// The control law v = −λ L̂⁺ (s − s*): exponential decrease of the error with rate λ, in feature
// space and through the real geometry of a camera moving in front of a planar object; velocity
// saturation that keeps the direction; adaptive gain; every refusal gives zero velocity.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "planar_scene.hpp"
#include "vservo/core/control_law.hpp"
#include "vservo/core/feature_error.hpp"
#include "vservo/core/interaction_model.hpp"
#include "vservo/core/invariant_selection.hpp"
#include "vservo/fixed/fixed_point.hpp"

using namespace vservo;

namespace {

ControlLawConfig<double> unsaturated(double lambda) {
  ControlLawConfig<double> config;
  config.gain = AdaptiveGain<double>::constant(lambda);
  config.limits = {1e6, 1e6};
  return config;
}

struct Servo {
  MomentSet<double> (*moments_of)(const Pose<double>&, const std::vector<Eigen::Vector2d>&);
  std::vector<Eigen::Vector2d> object;
  FeatureConfig config;
  FeatureReference<double> reference;
  FeatureVector<double> desired;
  InteractionMatrix<double> desired_interaction;
};

Servo make_servo(std::vector<Eigen::Vector2d> object, bool dense, ObjectSymmetry symmetry) {
  Servo servo{dense ? test::image_polygon_moments : test::image_point_moments, std::move(object), {}, {}, {}, {}};
  const Pose<double> desired_pose = test::camera_pose(0.5);
  const auto m = servo.moments_of(desired_pose, servo.object);
  const auto plane = Plane<double>::fronto_parallel(0.5);
  servo.config = select_invariants(m, plane, 0.5, symmetry).config;
  servo.reference = make_feature_reference(m, 0.5, servo.config).reference;
  const auto sample = compute_features_and_interaction(m, plane, servo.config, servo.reference);
  servo.desired = sample.s;
  servo.desired_interaction = sample.interaction;
  return servo;
}

// Runs the continuous-time loop with explicit Euler steps of dt on the camera pose; returns ‖e‖ at
// each step. L̂ is L* (desired), L(s) with the true plane (current) or their mean.
std::vector<double> run(const Servo& servo, Pose<double> cMo, InteractionModel model, double lambda, double dt, int steps,
                        Pose<double>* final_pose = nullptr) {
  std::vector<double> norms;
  const auto config = unsaturated(lambda);
  for (int k = 0; k <= steps; ++k) {
    const auto sample = compute_features_and_interaction(servo.moments_of(cMo, servo.object), test::object_plane(cMo),
                                                         servo.config, servo.reference);
    REQUIRE(sample.status == FeatureStatus::ok);
    const FeatureVector<double> e = feature_error(sample.s, servo.desired, servo.config.alpha);
    norms.push_back(e.norm());
    const auto command = compute_velocity(e, select_interaction(model, servo.desired_interaction, sample.interaction), config);
    REQUIRE(command.status == ControlStatus::ok);
    cMo = test::move_camera(cMo, dt * command.velocity);
  }
  if (final_pose) *final_pose = cMo;
  return norms;
}

}  // namespace

TEST_CASE("constant_interaction_gives_exact_geometric_decrease_in_feature_space", "[control]") {
  // ṡ = L v with the same L the law inverts: e_{k+1} = (1 − λ dt) e_k exactly, direction kept.
  const Servo servo = make_servo(test::complex_shape(), true, ObjectSymmetry::non_symmetric);
  const double lambda = 0.8, dt = 0.02;
  FeatureVector<double> e;
  e << 0.05, -0.03, 0.1, 0.02, -0.01, 0.4;
  const FeatureVector<double> direction = e.normalized();
  for (int k = 0; k < 100; ++k) {
    const auto command = compute_velocity(e, servo.desired_interaction, unsaturated(lambda));
    REQUIRE(command.status == ControlStatus::ok);
    const FeatureVector<double> next = e + dt * servo.desired_interaction * command.velocity;
    CHECK(next.norm() / e.norm() == Approx(1.0 - lambda * dt).epsilon(1e-10));
    CHECK((next.normalized() - direction).norm() < 1e-9);
    e = next;
  }
}

TEST_CASE("current_interaction_decreases_the_error_as_exp_minus_lambda_t_through_real_geometry", "[control]") {
  // With the exact current L, ė = L v = −λ e in continuous time whatever the pose, so ‖e(t)‖ =
  // ‖e0‖ exp(−λt). Euler steps of dt deviate by about λ² dt t / 2 = 1.5e-3 relative at t = 3 s
  // (λ = 1, dt = 1 ms); 1% tolerance. A wrong sign or coefficient in L breaks this at once.
  const double lambda = 1.0, dt = 1e-3;
  const Pose<double> start = test::camera_pose(0.62, Eigen::Vector3d(0.25, -0.2, 0.6), 0.06, -0.05);
  for (const auto& servo : {make_servo(test::complex_shape(), true, ObjectSymmetry::non_symmetric),
                            make_servo(test::rectangle(0.08, 0.04), true, ObjectSymmetry::centro_symmetric)}) {
    const std::vector<double> norms = run(servo, start, InteractionModel::current, lambda, dt, 3000);
    for (int k : {500, 1000, 2000, 3000}) {
      INFO("t = " << k * dt);
      CHECK(norms[static_cast<std::size_t>(k)] / norms[0] == Approx(std::exp(-lambda * k * dt)).epsilon(0.01));
    }
  }
}

TEST_CASE("every_interaction_model_converges_to_the_desired_pose_monotonically", "[control]") {
  // 12 s at λ = 1: the error falls by e^-12 ≈ 6e-6 at least, which puts the camera within 0.1 mm and
  // 1e-4 rad of the desired pose (features and pose errors are of the same size near the goal).
  const Servo servo = make_servo(test::complex_shape(), true, ObjectSymmetry::non_symmetric);
  const Pose<double> start = test::camera_pose(0.6, Eigen::Vector3d(0.2, -0.15, 0.5), 0.05, -0.03);
  for (InteractionModel model : {InteractionModel::desired, InteractionModel::current, InteractionModel::mean}) {
    INFO(to_string(model));
    Pose<double> final_pose;
    const std::vector<double> norms = run(servo, start, model, 1.0, 0.01, 1200, &final_pose);
    bool monotone = true;
    for (std::size_t k = 1; k < norms.size(); ++k) monotone = monotone && norms[k] < norms[k - 1];
    CHECK(monotone);
    const Pose<double> desired = test::camera_pose(0.5);
    CHECK((final_pose.translation() - desired.translation()).norm() < 1e-4);
    CHECK(theta_u(Eigen::Matrix3d(final_pose.linear() * desired.linear().transpose())).norm() < 1e-4);
  }
}

TEST_CASE("saturation_scales_the_whole_twist_and_keeps_its_direction", "[control]") {
  Twist<double> v;
  v << 0.5, -0.1, 0.05, 0.2, -1.4, 0.1;
  const VelocityLimits<double> limits{0.2, 0.7};
  const auto out = saturate_velocity(v, limits);
  CHECK(out.scale == Approx(0.4));  // translation binds: 0.2 / 0.5; rotation then 0.56 < 0.7
  CHECK(out.velocity.head<3>().cwiseAbs().maxCoeff() <= 0.2 + 1e-15);
  CHECK(out.velocity.tail<3>().cwiseAbs().maxCoeff() <= 0.7 + 1e-15);
  CHECK((out.velocity.normalized() - v.normalized()).norm() < 1e-15);
  Twist<double> fast_turn;
  fast_turn << 0.1, 0.0, 0.0, 0.0, 0.0, -2.8;
  CHECK(saturate_velocity(fast_turn, limits).scale == Approx(0.25));  // rotation binds: 0.7 / 2.8
  const auto untouched = saturate_velocity(Twist<double>(0.1 * v.normalized()), limits);
  CHECK(untouched.scale == 1.0);
}

TEST_CASE("adaptive_gain_goes_from_lambda_zero_to_lambda_infinity", "[control]") {
  const AdaptiveGain<double> gain{4.0, 0.4, 30.0};
  CHECK(gain.value(0.0) == Approx(4.0));
  CHECK(gain.value(1e3) == Approx(0.4));
  const double h = 1e-7;
  CHECK((gain.value(h) - gain.value(0.0)) / h == Approx(-30.0).epsilon(1e-5));
  CHECK(AdaptiveGain<double>::constant(0.7).value(12.0) == 0.7);
  CHECK(gain.valid());
  CHECK_FALSE((AdaptiveGain<double>{-1.0, 0.4, 1.0}.valid()));
}

TEST_CASE("control_law_refuses_bad_input_with_zero_velocity", "[control]") {
  const Servo servo = make_servo(test::complex_shape(), true, ObjectSymmetry::non_symmetric);
  const FeatureVector<double> e = FeatureVector<double>::Constant(0.1);
  const auto config = unsaturated(0.5);
  auto expect_refused = [](const ControlCommand<double>& c, ControlStatus why) {
    CHECK(c.status == why);
    CHECK(c.velocity.isZero(0.0));
  };
  FeatureVector<double> nan_error = e;
  nan_error(2) = std::numeric_limits<double>::quiet_NaN();
  expect_refused(compute_velocity(nan_error, servo.desired_interaction, config), ControlStatus::non_finite_input);
  InteractionMatrix<double> inf_l = servo.desired_interaction;
  inf_l(1, 4) = std::numeric_limits<double>::infinity();
  expect_refused(compute_velocity(e, inf_l, config), ControlStatus::non_finite_input);
  InteractionMatrix<double> singular = servo.desired_interaction;
  singular.row(4) = singular.row(3);
  expect_refused(compute_velocity(e, singular, config), ControlStatus::rank_deficient);
  InteractionMatrix<double> ill = servo.desired_interaction;
  ill.row(4) = ill.row(3) + 1e-6 * ill.row(4);
  expect_refused(compute_velocity(e, ill, config), ControlStatus::ill_conditioned);
  auto bad = config;
  bad.limits.max_rotation = 0.0;
  expect_refused(compute_velocity(e, servo.desired_interaction, bad), ControlStatus::invalid_config);
  bad = config;
  bad.gain = AdaptiveGain<double>::constant(std::numeric_limits<double>::quiet_NaN());
  expect_refused(compute_velocity(e, servo.desired_interaction, bad), ControlStatus::invalid_config);
}

// The law on a pseudo-inverse computed once (MomentServo's L* for L̂ = L*) is the law on its
// matrix, bit for bit: same velocity, gain, rank, condition number and the same refusals of a
// rank-deficient or ill-conditioned L̂, in double and in Q15.16.
template <typename S>
ControlStatus check_precomputed_inverse_matches(const InteractionMatrix<double>& l, const FeatureVector<double>& e) {
  const InteractionMatrix<S> ls = l.cast<S>();
  const FeatureVector<S> es = e.cast<S>();
  ControlLawConfig<S> config;
  config.gain = AdaptiveGain<S>::constant(S(0.5));
  const ControlCommand<S> direct = compute_velocity(es, ls, config);
  const ControlCommand<S> cached = compute_velocity(es, pseudo_inverse(ls), config);
  CHECK(cached.status == direct.status);
  CHECK(cached.rank == direct.rank);
  CHECK(cached.condition_number == direct.condition_number);
  CHECK(cached.gain == direct.gain);
  CHECK(cached.saturation_scale == direct.saturation_scale);
  for (int k = 0; k < 6; ++k) CHECK(cached.velocity(k) == direct.velocity(k));
  return direct.status;
}

TEST_CASE("a_precomputed_pseudo_inverse_gives_the_law_of_its_matrix_bit_for_bit", "[control]") {
  const Servo servo = make_servo(test::complex_shape(), true, ObjectSymmetry::non_symmetric);
  const FeatureVector<double> e = (FeatureVector<double>() << 0.01, -0.02, 0.015, 0.05, -0.03, 0.1).finished();
  InteractionMatrix<double> singular = servo.desired_interaction;
  singular.row(4) = singular.row(3);
  InteractionMatrix<double> ill = servo.desired_interaction;
  ill.row(4) = ill.row(3) + 1e-4 * ill.row(4);
  using Q16 = fixed::Fixed<16>;
  CHECK(check_precomputed_inverse_matches<double>(servo.desired_interaction, e) == ControlStatus::ok);
  CHECK(check_precomputed_inverse_matches<double>(singular, e) == ControlStatus::rank_deficient);
  CHECK(check_precomputed_inverse_matches<double>(ill, e) == ControlStatus::ill_conditioned);
  // In Q15.16 the equal rows leave σ_min a few ulp: refused as rank-deficient or ill-conditioned.
  fixed::clear_saturation();
  CHECK(check_precomputed_inverse_matches<Q16>(servo.desired_interaction, e) == ControlStatus::ok);
  CHECK(check_precomputed_inverse_matches<Q16>(singular, e) != ControlStatus::ok);
  CHECK(check_precomputed_inverse_matches<Q16>(ill, e) != ControlStatus::ok);
}

// The law with the SVD started from the previous step's V, along the real servo of the complex
// shape with L̂ = L: each step's velocity is the cold law's to the rounding of the rotations
// (1e-12 of its size in double), the refusals are the cold law's, and the start carried is V.
TEST_CASE("the_warm_started_law_gives_the_cold_laws_velocity_along_a_servo", "[control]") {
  const Servo servo = make_servo(test::complex_shape(), true, ObjectSymmetry::non_symmetric);
  const auto config = unsaturated(1.0);
  Pose<double> cMo = test::camera_pose(0.6, Eigen::Vector3d(0.2, -0.15, 0.5), 0.05, -0.03);
  SvdWarmStart<double> start;
  double worst = 0;
  for (int k = 0; k < 300; ++k) {
    const auto sample = compute_features_and_interaction(servo.moments_of(cMo, servo.object), test::object_plane(cMo),
                                                         servo.config, servo.reference);
    REQUIRE(sample.status == FeatureStatus::ok);
    const FeatureVector<double> e = feature_error(sample.s, servo.desired, servo.config.alpha);
    const auto cold = compute_velocity(e, sample.interaction, config);
    const auto warm = compute_velocity(e, sample.interaction, config, start);
    REQUIRE(cold.status == ControlStatus::ok);
    REQUIRE(warm.status == ControlStatus::ok);
    CHECK(warm.rank == cold.rank);
    CHECK(warm.condition_number == Approx(cold.condition_number).epsilon(1e-12));
    worst = std::max(worst, (warm.velocity - cold.velocity).norm() / cold.velocity.norm());
    // The start carried is this L̂'s V: L̂ V has orthogonal columns (VᵀL̂ᵀL̂V = Σ², diagonal).
    const Eigen::Matrix<double, 6, 6> gram =
        (sample.interaction * start.v).transpose() * (sample.interaction * start.v);
    CHECK((gram - Eigen::Matrix<double, 6, 6>(gram.diagonal().asDiagonal())).cwiseAbs().maxCoeff() < 1e-12);
    cMo = test::move_camera(cMo, 0.01 * warm.velocity);
  }
  INFO("worst relative velocity difference " << worst);
  CHECK(worst < 1e-12);
  InteractionMatrix<double> singular = servo.desired_interaction;
  singular.row(4) = singular.row(3);
  const FeatureVector<double> e = FeatureVector<double>::Constant(0.01);
  CHECK(compute_velocity(e, singular, config, start).status == compute_velocity(e, singular, config).status);
  InteractionMatrix<double> not_finite = servo.desired_interaction;
  not_finite(2, 3) = std::numeric_limits<double>::quiet_NaN();
  CHECK(compute_velocity(e, not_finite, config, start).status == ControlStatus::non_finite_input);
}
