// The 2½D servo (pose_servo.hpp): its interaction matrix against finite differences of the
// features under camera motion, at several poses and rotation sizes (including the small-angle
// branch); the error decays as e^(−λt) through the real geometry; invalid poses are refused.
#include <catch2/catch.hpp>

#include <cmath>

#include "vservo/common/se3.hpp"
#include "vservo/core/pose_servo.hpp"

using namespace vservo;

namespace {

struct Measured {
  Eigen::Vector3d t;
  Eigen::Vector3d tu;
};

Measured measure(const Pose<double>& cMo) { return {cMo.translation(), theta_u(Eigen::Matrix3d(cMo.linear()))}; }

Pose<double> make_pose(const Eigen::Vector3d& t, const Eigen::Vector3d& tu) {
  Pose<double> p = Pose<double>::Identity();
  p.linear() = rotation_exp(tu);
  p.translation() = t;
  return p;
}

// The camera moves by twist ξ for time h: c'Mo = exp(ξh)⁻¹ · cMo (se3.hpp conventions).
Pose<double> move(const Pose<double>& cMo, const Twist<double>& xi, double h) {
  return twist_exp<double>(xi * h).inverse() * cMo;
}

}  // namespace

TEST_CASE("pose_interaction_matches_finite_differences") {
  const Measured desired = measure(make_pose({0.01, -0.02, 0.5}, {0.0, 0.0, 0.0}));
  const Eigen::Vector3d rotations[] = {{0.0, 0.0, 0.0}, {1e-5, -2e-5, 3e-5}, {0.3, -0.2, 0.5}, {1.2, 0.8, -1.1}};
  for (const Eigen::Vector3d& tu : rotations) {
    const Pose<double> cMo = make_pose({0.07, -0.03, 0.62}, tu);
    const Measured m = measure(cMo);
    const PoseFeatures<double> f = pose_features<double>(m.t, m.tu, desired.t, desired.tu);
    REQUIRE(f.valid);
    for (int axis = 0; axis < 6; ++axis) {
      Twist<double> xi = Twist<double>::Zero();
      xi(axis) = 1.0;
      const double h = 1e-6;
      const Measured plus = measure(move(cMo, xi, h));
      const Measured minus = measure(move(cMo, xi, -h));
      const auto fp = pose_features<double>(plus.t, plus.tu, desired.t, desired.tu);
      const auto fm = pose_features<double>(minus.t, minus.tu, desired.t, desired.tu);
      const FeatureVector<double> numeric = (fp.error - fm.error) / (2 * h);
      INFO("rotation " << tu.transpose() << " axis " << axis);
      // Central differences at h = 1e-6: truncation ~h² ≈ 1e-12, rounding ~ε/h ≈ 1e-10.
      CHECK((numeric - f.interaction.col(axis)).norm() < 1e-7);
    }
  }
}

TEST_CASE("pose_servo_error_decays_exponentially_through_the_geometry") {
  const Measured desired = measure(make_pose({0.0, 0.0, 0.5}, {0.0, 0.0, 0.0}));
  Pose<double> cMo = make_pose({0.12, -0.08, 0.8}, {0.4, -0.5, 0.9});
  ControlLawConfig<double> law;
  law.gain = AdaptiveGain<double>::constant(1.0);
  law.limits = {1e3, 1e3};
  const double dt = 1e-3;
  Measured m = measure(cMo);
  const double initial = pose_features<double>(m.t, m.tu, desired.t, desired.tu).error.norm();
  for (int k = 0; k < 2000; ++k) {  // 2 s at λ = 1
    m = measure(cMo);
    const PoseFeatures<double> f = pose_features<double>(m.t, m.tu, desired.t, desired.tu);
    const ControlCommand<double> v = compute_velocity(f.error, f.interaction, law);
    REQUIRE(v.status == ControlStatus::ok);
    cMo = move(cMo, v.velocity, dt);
  }
  m = measure(cMo);
  const double final_error = pose_features<double>(m.t, m.tu, desired.t, desired.tu).error.norm();
  // Exact L: ė = −λe, so after 2 s the error is e^(−2) of the start; Euler steps of 1 ms deviate
  // by O(λdt) = 0.1% relative.
  CHECK(final_error / initial == Approx(std::exp(-2.0)).epsilon(0.01));
}

TEST_CASE("pose_features_refuse_invalid_poses") {
  const Eigen::Vector3d ok_t(0, 0, 0.5);
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  CHECK_FALSE(pose_features<double>({0, 0, -0.5}, zero, ok_t, zero).valid);  // behind the camera
  CHECK_FALSE(pose_features<double>({0, 0, 0.0}, zero, ok_t, zero).valid);
  CHECK_FALSE(pose_features<double>(ok_t, {4.0, 0, 0}, ok_t, zero).valid);   // |θ| > π
  CHECK_FALSE(pose_features<double>(ok_t, {std::nan(""), 0, 0}, ok_t, zero).valid);
  CHECK_FALSE(pose_features<double>(ok_t, zero, {0, 0, 0.0}, zero).valid);
  CHECK(pose_features<double>(ok_t, zero, ok_t, zero).valid);
  CHECK(pose_features<double>(ok_t, zero, ok_t, zero).error.norm() == 0.0);
}
