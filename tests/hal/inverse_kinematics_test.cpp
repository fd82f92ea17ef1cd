// reach_camera_pose: the configuration found reproduces the target camera pose by the forward
// kinematics, lies within the joint limits, and an unreachable target gives nullopt.
#include <cmath>
#include <random>

#include <catch2/catch.hpp>

#include "vservo/common/se3.hpp"
#include "vservo/hal/arm_kinematics.hpp"
#include "vservo/hal/inverse_kinematics.hpp"

using namespace vservo;
using namespace vservo::hal;

namespace {

constexpr double kDegree = M_PI / 180.0;

// Targets ᵇMc(q) for q drawn within ±0.3 rad of a centre (fixed seed), the seed being the centre:
// the solution branch next to the seed exists by construction.
std::vector<Vector6d> configurations_near(const Vector6d& centre, unsigned seed, int count) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  std::vector<Vector6d> qs;
  for (int k = 0; k < count; ++k) {
    Vector6d q = centre;
    for (int i = 0; i < 6; ++i) q(i) += u(rng);
    qs.push_back(q);
  }
  return qs;
}

bool within_limits(const ArmParameters& p, const Vector6d& q) {
  return (q.array() >= p.joint_lower.array()).all() && (q.array() <= p.joint_upper.array()).all();
}

}  // namespace

TEST_CASE("reached_configuration_reproduces_the_target_camera_pose", "[inverse_kinematics]") {
  // The iteration stops once the pose error is below its 1e-9 m / 1e-9 rad tolerances, so the
  // forward kinematics of the result equals the target within 1e-9 in translation (m) and in the
  // rotation angle of ᵗMc (rad); and it stays within the joint limits. Around the home (ready)
  // configuration and around (0, −100, 220, 0, 90, 0)°, seeded at the centre.
  const ArmParameters p = viper850_parameters();
  const ArmKinematics kinematics(p);
  Vector6d other;
  other << 0.0, -100.0, 220.0, 0.0, 90.0, 0.0;
  other *= kDegree;
  for (const Vector6d& centre : {p.home, other}) {
    REQUIRE(within_limits(p, centre));
    for (const Vector6d& q_target : configurations_near(centre, 20260117u, 20)) {
      REQUIRE(within_limits(p, q_target));  // ±0.3 rad stays inside the limits at both centres
      const Pose<double> target = kinematics.base_M_camera(q_target);
      const std::optional<Vector6d> q = reach_camera_pose(p, target, centre);
      INFO("centre " << (centre / kDegree).transpose() << "°, target q " << (q_target / kDegree).transpose() << "°");
      REQUIRE(q.has_value());
      const Pose<double> reached = kinematics.base_M_camera(*q);
      CHECK((reached.translation() - target.translation()).norm() < 1e-9);
      CHECK(theta_u<double>(Eigen::Matrix3d(reached.linear().transpose() * target.linear())).norm() < 1e-9);
      CHECK(within_limits(p, *q));
    }
  }
}

TEST_CASE("seed_at_the_solution_returns_it_unchanged", "[inverse_kinematics]") {
  // Already there: the first error check passes and the seed itself comes back.
  const ArmParameters p = viper850_parameters();
  const std::optional<Vector6d> q = reach_camera_pose(p, ArmKinematics(p).base_M_camera(p.home), p.home);
  REQUIRE(q.has_value());
  CHECK(*q == p.home);
}

TEST_CASE("target_out_of_reach_gives_nullopt", "[inverse_kinematics]") {
  // The Viper 850 reaches about 0.85 m from its shoulder: a camera pose moved 2 m from the home
  // pose (along each base axis in turn) has no configuration at all.
  const ArmParameters p = viper850_parameters();
  const Pose<double> home = ArmKinematics(p).base_M_camera(p.home);
  for (int axis = 0; axis < 3; ++axis) {
    Pose<double> far = home;
    far.translation()(axis) += 2.0;
    INFO("axis " << axis);
    CHECK_FALSE(reach_camera_pose(p, far, p.home).has_value());
  }
}
