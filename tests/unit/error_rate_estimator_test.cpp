// The estimate ê_t of ∂e/∂t (error_rate_estimator.hpp) on closed forms: a ramp with the camera at
// rest converges to its slope at the filter's geometric rate (1 − β)^k; the rate the camera's own
// command causes (L v) is subtracted exactly; the bound scales the whole estimate; reset forgets
// everything; non-finite input changes nothing and says so. Double and float.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "vservo/core/error_rate_estimator.hpp"

using namespace vservo;

namespace {

template <typename S>
FeatureVector<S> vector_of(double a, double b, double c, double d, double e, double f) {
  FeatureVector<S> v;
  v << S(a), S(b), S(c), S(d), S(e), S(f);
  return v;
}

// Tolerance of a quantity of size 1 after k filter steps: a few ε per step.
template <typename S>
S tolerance(int steps) {
  return S(64) * std::numeric_limits<S>::epsilon() * S(steps);
}

}  // namespace

TEMPLATE_TEST_CASE("error_rate_of_a_ramp_with_the_camera_at_rest_converges_to_its_slope", "", double, float) {
  using S = TestType;
  const S dt = S(0.01);
  const ErrorRateSettings<S> settings{};  // τ = 0.1 s: β = 1/11
  const S beta = dt / (settings.time_constant + dt);
  const FeatureVector<S> a = vector_of<S>(0.1, -0.2, 0.05, 0.3, -0.1, 0.2);
  const FeatureVector<S> b = vector_of<S>(0.1, 0.05, -0.02, 0.3, -0.4, 0.01);  // 1/s
  ErrorRateEstimator<S> estimator;
  REQUIRE(estimator.update(a, dt, settings) == ErrorRateStatus::first_sample);
  CHECK(estimator.rate().isZero());
  // e_k = a + b·kΔt: every bracket is b, so ê_k = (1 − (1 − β)^k) b.
  for (int k = 1; k <= 400; ++k) {
    const FeatureVector<S> e = a + b * (dt * S(k));
    REQUIRE(estimator.update(e, dt, settings) == ErrorRateStatus::updated);
    const S remaining = std::pow(S(1) - beta, S(k));
    // (e_k − e_k−1)/Δt carries the rounding of e (ε|a|) amplified by 1/Δt.
    const S slack = tolerance<S>(k) / dt;
    INFO("k = " << k);
    REQUIRE((estimator.rate() - (S(1) - remaining) * b).cwiseAbs().maxCoeff() <= slack);
  }
  // After 400 steps (1 − β)^400 = 3e-17: the slope itself.
  CHECK((estimator.rate() - b).cwiseAbs().maxCoeff() <= tolerance<S>(400) / dt);
}

TEMPLATE_TEST_CASE("error_rate_subtracts_what_the_commanded_velocity_causes", "", double, float) {
  using S = TestType;
  const S dt = S(0.02);
  ErrorRateSettings<S> settings;
  settings.time_constant = S(0);  // β = 1: the estimate is the bracket itself
  InteractionMatrix<S> l;
  for (int r = 0; r < 6; ++r) {
    for (int c = 0; c < 6; ++c) l(r, c) = S(0.1) * S(r + 1) - S(0.07) * S(c) + (r == c ? S(2) : S(0));
  }
  Twist<S> v;
  v << S(0.05), S(-0.02), S(0.01), S(0.2), S(-0.1), S(0.3);
  const FeatureVector<S> object_rate = vector_of<S>(0.03, -0.01, 0.02, 0.0, 0.05, -0.04);
  const FeatureVector<S> e0 = vector_of<S>(0.2, 0.1, -0.1, 0.05, 0.0, 0.3);
  // The camera moved with v for Δt and the object contributed its own rate: ė = L v + ∂e/∂t.
  const FeatureVector<S> e1 = e0 + dt * (l * v + object_rate);
  ErrorRateEstimator<S> estimator;
  REQUIRE(estimator.update(e0, dt, settings) == ErrorRateStatus::first_sample);
  REQUIRE(estimator.commanded(l, v));
  REQUIRE(estimator.update(e1, dt, settings) == ErrorRateStatus::updated);
  // |L v| ≈ 0.7: the difference (e1 − e0)/Δt holds the rounding of e (ε · 0.3) times 1/Δt.
  CHECK((estimator.rate() - object_rate).cwiseAbs().maxCoeff() <= tolerance<S>(1) / dt);

  // Without the command the same measurements are read as the object's motion: L v is what differs.
  ErrorRateEstimator<S> blind;
  blind.update(e0, dt, settings);
  blind.update(e1, dt, settings);
  CHECK((blind.rate() - (object_rate + l * v)).cwiseAbs().maxCoeff() <= tolerance<S>(1) / dt);

  // The command counts for one period only: the next bracket assumes a camera at rest unless told.
  const FeatureVector<S> e2 = e1 + dt * object_rate;
  REQUIRE(estimator.update(e2, dt, settings) == ErrorRateStatus::updated);
  CHECK((estimator.rate() - object_rate).cwiseAbs().maxCoeff() <= tolerance<S>(2) / dt);
}

TEMPLATE_TEST_CASE("error_rate_is_bounded_as_a_whole_vector", "", double, float) {
  using S = TestType;
  const S dt = S(0.01);
  ErrorRateSettings<S> settings;
  settings.time_constant = S(0);
  settings.max_rate = S(0.5);
  ErrorRateEstimator<S> estimator;
  estimator.update(FeatureVector<S>::Zero(), dt, settings);
  // A jump of 0.02 and 0.01 in one period reads as 2/s and 1/s: scaled by 0.25 to (0.5, 0.25).
  const FeatureVector<S> jump = vector_of<S>(0.02, 0.01, 0.0, 0.0, 0.0, 0.0);
  REQUIRE(estimator.update(jump, dt, settings) == ErrorRateStatus::clamped);
  CHECK(estimator.rate()(0) == Approx(0.5).epsilon(1e-5));
  CHECK(estimator.rate()(1) == Approx(0.25).epsilon(1e-5));
  CHECK(estimator.rate().template tail<4>().isZero());
}

TEMPLATE_TEST_CASE("error_rate_reset_forgets_the_estimate_and_the_previous_measurement", "", double, float) {
  using S = TestType;
  const S dt = S(0.01);
  const ErrorRateSettings<S> settings{};
  ErrorRateEstimator<S> estimator;
  estimator.update(FeatureVector<S>::Zero(), dt, settings);
  estimator.update(FeatureVector<S>::Constant(S(0.001)), dt, settings);
  REQUIRE_FALSE(estimator.rate().isZero());
  REQUIRE(estimator.has_previous());
  estimator.reset();
  CHECK(estimator.rate().isZero());
  CHECK_FALSE(estimator.has_previous());
  // The next measurement starts a new difference: far from the last one, it is not a rate.
  CHECK(estimator.update(FeatureVector<S>::Constant(S(0.5)), dt, settings) == ErrorRateStatus::first_sample);
  CHECK(estimator.rate().isZero());
}

TEMPLATE_TEST_CASE("error_rate_refuses_non_finite_input_and_stays_unchanged", "", double, float) {
  using S = TestType;
  const S dt = S(0.01);
  const ErrorRateSettings<S> settings{};
  ErrorRateEstimator<S> estimator;
  estimator.update(FeatureVector<S>::Zero(), dt, settings);
  estimator.update(FeatureVector<S>::Constant(S(0.001)), dt, settings);
  const FeatureVector<S> before = estimator.rate();

  FeatureVector<S> nan_error = FeatureVector<S>::Constant(S(0.002));
  nan_error(3) = std::numeric_limits<S>::quiet_NaN();
  CHECK(estimator.update(nan_error, dt, settings) == ErrorRateStatus::invalid_input);
  CHECK(estimator.update(FeatureVector<S>::Constant(S(0.002)), std::numeric_limits<S>::infinity(), settings) ==
        ErrorRateStatus::invalid_input);
  CHECK(estimator.update(FeatureVector<S>::Constant(S(0.002)), S(0), settings) == ErrorRateStatus::invalid_input);
  ErrorRateSettings<S> bad = settings;
  bad.max_rate = -S(1);
  CHECK(estimator.update(FeatureVector<S>::Constant(S(0.002)), dt, bad) == ErrorRateStatus::invalid_input);
  CHECK(estimator.rate() == before);

  Twist<S> inf_velocity = Twist<S>::Zero();
  inf_velocity(0) = std::numeric_limits<S>::infinity();
  CHECK_FALSE(estimator.commanded(InteractionMatrix<S>::Identity(), inf_velocity));
  // The refused command left the camera's contribution at zero: the next bracket is the slope.
  REQUIRE(estimator.update(FeatureVector<S>::Constant(S(0.002)), dt, settings) == ErrorRateStatus::updated);
  const S beta = dt / (settings.time_constant + dt);
  const FeatureVector<S> expected = (S(1) - beta) * before + beta * FeatureVector<S>::Constant(S(0.1));
  CHECK((estimator.rate() - expected).cwiseAbs().maxCoeff() <= tolerance<S>(1) / dt);
}
