// LockstepArm (hal/simulated_arm): a granted period is integrated inside the command that follows the grant,
// so the joint state read after the command is the pose one period later — exactly what
// SimulatedArm::advance(period) gives; commands outside a grant move nothing; a grant no command
// used is integrated at end_period().
#include <catch2/catch.hpp>

#include "vservo/hal/arm_parameters.hpp"
#include "vservo/hal/lockstep_arm.hpp"

using namespace vservo;

namespace {

constexpr double kPeriod = 0.02;

hal::CameraTwist twist() {
  hal::CameraTwist t;
  t << 0.05F, -0.02F, 0.03F, 0.1F, -0.05F, 0.2F;
  return t;
}

}  // namespace

TEST_CASE("lockstep_arm_runs_a_granted_period_inside_the_command") {
  const hal::ArmParameters p = hal::viper850_parameters();
  hal::SimulatedArm reference(p, p.home);
  hal::SimulatedArm inner(p, p.home);
  hal::LockstepArm arm(inner, kPeriod);
  REQUIRE(reference.enable() == hal::ArmStatus::ok);
  REQUIRE(arm.enable() == hal::ArmStatus::ok);
  REQUIRE(reference.command_camera_velocity(twist()) == hal::ArmStatus::ok);
  reference.advance(kPeriod);

  arm.grant_period();
  REQUIRE(arm.command_camera_velocity(twist()) == hal::ArmStatus::ok);
  hal::JointState after;
  REQUIRE(arm.read_joint_state(after) == hal::ArmStatus::ok);
  // The same integration of the same command: equal to the last bit.
  CHECK(after.position == reference.joint_positions().cast<float>());
  CHECK((inner.joint_positions() - reference.joint_positions()).cwiseAbs().maxCoeff() == 0.0);
  arm.end_period();  // already used by the command: nothing more moves
  CHECK((inner.joint_positions() - reference.joint_positions()).cwiseAbs().maxCoeff() == 0.0);
}

TEST_CASE("lockstep_arm_moves_only_in_granted_periods") {
  const hal::ArmParameters p = hal::viper850_parameters();
  hal::SimulatedArm inner(p, p.home);
  hal::LockstepArm arm(inner, kPeriod);
  REQUIRE(arm.enable() == hal::ArmStatus::ok);
  REQUIRE(arm.command_camera_velocity(twist()) == hal::ArmStatus::ok);  // no grant: held, not run
  CHECK((inner.joint_positions() - p.home).cwiseAbs().maxCoeff() == 0.0);
  arm.grant_period();
  arm.end_period();  // the held command runs for the period no command used
  CHECK((inner.joint_positions() - p.home).cwiseAbs().maxCoeff() > 1e-4);
}

TEST_CASE("lockstep_arm_refuses_a_period_that_is_not_positive") {
  const hal::ArmParameters p = hal::viper850_parameters();
  hal::SimulatedArm inner(p, p.home);
  CHECK_THROWS_AS(hal::LockstepArm(inner, 0.0), std::invalid_argument);
  CHECK_THROWS_AS(hal::LockstepArm(inner, -0.01), std::invalid_argument);
}
