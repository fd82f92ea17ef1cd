// CameraVelocityResolver: ViSP-style saturation that keeps the direction, exact inversion away from
// singularities, bounded damped solutions and the singular report at the wrist singularity.
#include <cmath>
#include <limits>

#include <Eigen/SVD>
#include <catch2/catch.hpp>

#include "vservo/hal/camera_velocity_resolver.hpp"

using namespace vservo;
using namespace vservo::hal;

namespace {

Twist<double> twist(double vx, double vy, double vz, double wx, double wy, double wz) {
  Twist<double> t;
  t << vx, vy, vz, wx, wy, wz;
  return t;
}

// |a/|a| − b/|b||: zero for parallel vectors of the same sense.
double direction_error(const Twist<double>& a, const Twist<double>& b) {
  return (a.normalized() - b.normalized()).norm();
}

Vector6d wrist_singular_configuration() {
  Vector6d q = viper850_parameters().home;
  q(4) = 0.0;
  return q;
}

}  // namespace

TEST_CASE("saturation_scales_the_whole_twist_and_keeps_its_direction") {
  const ArmParameters p = viper850_parameters();
  const CameraVelocityResolver resolver(p);
  // Twists sized from the arm's own bounds, so that the sections hold whatever they are.
  const double v = p.max_translation_speed;
  const double w = p.max_rotation_speed;
  SECTION("translation bound binds") {
    const Twist<double> xi = twist(3.0 * v, -1.5 * v, v, 0.1 * w, 0.0, -0.2 * w);
    const ResolvedVelocity r = resolver.resolve(p.home, xi);
    CHECK(r.saturated_twist.head<3>().norm() == Approx(p.max_translation_speed).epsilon(1e-14));
    CHECK(r.saturated_twist.tail<3>().norm() < p.max_rotation_speed);
    CHECK(direction_error(r.saturated_twist, xi) < 1e-14);
    CHECK(r.twist_scale == Approx(v / xi.head<3>().norm()).epsilon(1e-14));
  }
  SECTION("rotation bound binds") {
    const Twist<double> xi = twist(0.05 * v, 0.0, 0.1 * v, 2.0 * w, -1.4 * w, 0.7 * w);
    const ResolvedVelocity r = resolver.resolve(p.home, xi);
    CHECK(r.saturated_twist.tail<3>().norm() == Approx(p.max_rotation_speed).epsilon(1e-14));
    CHECK(direction_error(r.saturated_twist, xi) < 1e-14);
  }
  SECTION("a twist within both bounds is left alone") {
    const Twist<double> xi = twist(0.05, 0.02, -0.03, 0.1, 0.2, -0.1);
    const ResolvedVelocity r = resolver.resolve(p.home, xi);
    CHECK(r.twist_scale == 1.0);
    CHECK(r.saturated_twist == xi);
  }
}

TEST_CASE("away_from_singularities_the_joint_velocity_realises_the_twist_exactly") {
  // No damping (σmin = 0.19 > ε = 0.04 at home): J q̇ = ξ to rounding, |J| |q̇| ε ≈ 1e-15.
  const ArmParameters p = viper850_parameters();
  const CameraVelocityResolver resolver(p);
  const Twist<double> xi = twist(0.05, -0.04, 0.03, 0.1, -0.2, 0.15);
  const ResolvedVelocity r = resolver.resolve(p.home, xi);
  CHECK(r.status == ResolverStatus::ok);
  CHECK(r.largest_damping == 0.0);
  CHECK(r.joint_speed_scale == 1.0);
  CHECK((resolver.kinematics().camera_jacobian(p.home) * r.joint_velocity - xi).norm() < 1e-13);
  CHECK((r.achieved_twist - xi).norm() < 1e-13);
  CHECK(r.relative_residual < 1e-13);
}

TEST_CASE("joint_speed_limits_scale_all_joints_together_and_keep_the_camera_direction") {
  // A fast rotation about the optical axis at a configuration that needs fast wrist joints: q̇ is
  // scaled by one factor, so the achieved twist stays parallel to the saturated one.
  ArmParameters p = viper850_parameters();
  p.max_joint_speed.setConstant(0.3);
  const CameraVelocityResolver resolver(p);
  const Twist<double> xi = twist(0.15, 0.0, 0.1, 0.0, 0.3, 0.6);
  const ResolvedVelocity r = resolver.resolve(p.home, xi);
  REQUIRE(r.joint_speed_scale < 1.0);
  CHECK(r.joint_velocity.cwiseAbs().maxCoeff() == Approx(0.3).epsilon(1e-14));
  CHECK((r.joint_velocity.cwiseAbs().array() <= p.max_joint_speed.array() * (1 + 1e-15)).all());
  CHECK(direction_error(r.achieved_twist, r.saturated_twist) < 1e-13);
  CHECK(r.achieved_twist.norm() == Approx(r.joint_speed_scale * r.saturated_twist.norm()).epsilon(1e-13));
  CHECK(joint_speed_scale(Vector6d::Constant(0.1), p.max_joint_speed) == 1.0);
}

TEST_CASE("at_the_wrist_singularity_an_unrealisable_twist_is_reported_singular_with_bounded_joint_speeds") {
  // At q5 = 0 the camera cannot move along u6, the left singular vector of σ6 = 0. With λmax = ε
  // the gain σ/(σ² + λ²) of the damped inverse is σ/ε² ≤ 1/ε below ε and 1/σ ≤ 1/ε above it, so
  // |q̇| ≤ |ξ|/ε whatever the configuration (before the joint-speed scaling, which only shrinks).
  const ArmParameters p = viper850_parameters();
  REQUIRE(p.max_damping == p.singular_value_threshold);
  const CameraVelocityResolver resolver(p);
  const Vector6d q = wrist_singular_configuration();
  const Eigen::JacobiSVD<Matrix6d> svd(resolver.kinematics().camera_jacobian(q), Eigen::ComputeFullU);
  const Twist<double> unreachable = 0.2 * svd.matrixU().col(5);
  const ResolvedVelocity r = resolver.resolve(q, unreachable);
  CHECK(r.status == ResolverStatus::singular);
  CHECK(r.relative_residual > 0.99);  // the motion along u6 is lost entirely
  CHECK(r.joint_velocity.allFinite());
  CHECK(r.joint_velocity.norm() / r.joint_speed_scale <= unreachable.norm() / p.singular_value_threshold);
  CHECK(r.largest_damping == Approx(p.max_damping).epsilon(1e-9));
  // The damped solution never moves the camera against the twist: ξᵀ J q̇ = Σ σ²/(σ²+λ²) (uᵢᵀξ)² ≥ 0.
  CHECK(r.achieved_twist.dot(unreachable) >= -1e-15);
}

TEST_CASE("at_the_wrist_singularity_a_realisable_twist_is_still_ok") {
  // Only σ6 is damped (per-value damping), so a twist with no u6 component is realised exactly.
  const ArmParameters p = viper850_parameters();
  const CameraVelocityResolver resolver(p);
  const Vector6d q = wrist_singular_configuration();
  Vector6d qd;
  qd << 0.05, -0.04, 0.03, 0.0, 0.1, 0.0;
  const Twist<double> reachable = resolver.kinematics().camera_jacobian(q) * qd;
  const ResolvedVelocity r = resolver.resolve(q, reachable);
  CHECK(r.status == ResolverStatus::ok);
  CHECK((r.achieved_twist - reachable).norm() < 1e-12);
}

TEST_CASE("approaching_the_wrist_singularity_the_joint_speeds_stay_bounded") {
  // A twist with a component along the vanishing direction, resolved as q5 → 0: the undamped inverse
  // would grow as 1/σ6; the damped one stays below |ξ|/ε (see above) at every q5.
  const ArmParameters p = viper850_parameters();
  const CameraVelocityResolver resolver(p);
  const Twist<double> xi = twist(0.05, 0.05, 0.0, 0.2, 0.2, 0.2);
  for (double q5 : {0.3, 0.1, 0.03, 0.01, 1e-3, 1e-5, 0.0, -1e-3}) {
    Vector6d q = wrist_singular_configuration();
    q(4) = q5;
    const ResolvedVelocity r = resolver.resolve(q, xi);
    CHECK(r.joint_velocity.norm() / r.joint_speed_scale <= xi.norm() / p.singular_value_threshold * (1 + 1e-12));
  }
}

TEST_CASE("non_finite_twist_is_invalid_and_gives_zero_joint_velocity") {
  const ArmParameters p = viper850_parameters();
  const CameraVelocityResolver resolver(p);
  const ResolvedVelocity r = resolver.resolve(p.home, twist(0.0, std::numeric_limits<double>::quiet_NaN(), 0, 0, 0, 0));
  CHECK(r.status == ResolverStatus::invalid_twist);
  CHECK(r.joint_velocity == Vector6d::Zero());
}
