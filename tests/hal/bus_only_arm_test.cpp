// The bus-only arm: it reports the installed position at rest, keeps the last commanded twist for
// the bus, refuses joint-space commands and forgets the twist on an emergency stop.
#include <catch2/catch.hpp>

#include "vservo/hal/bus_only_arm.hpp"

using namespace vservo::hal;

TEST_CASE("bus_only_arm_reports_its_installed_position_at_rest") {
  JointVector q;
  q << 0.0F, -1.5F, 3.1F, 0.0F, 1.0F, 0.0F;
  const BusOnlyArm arm(q);
  JointState state;
  REQUIRE(arm.read_joint_state(state) == ArmStatus::ok);
  CHECK(state.position == q);
  CHECK(state.velocity.isZero());
  JointState zero;
  REQUIRE(BusOnlyArm().read_joint_state(zero) == ArmStatus::ok);
  CHECK(zero.position.isZero());
}

TEST_CASE("bus_only_arm_keeps_the_commanded_twist_until_an_emergency_stop") {
  BusOnlyArm arm;
  const CameraTwist twist = CameraTwist::Constant(0.1F);
  CHECK(arm.command_camera_velocity(twist) == ArmStatus::not_enabled);
  REQUIRE(arm.enable() == ArmStatus::ok);
  CHECK(arm.command_camera_velocity(twist) == ArmStatus::ok);
  CHECK(arm.last_command() == twist);
  CHECK(arm.command_joint_velocity(JointVector::Zero()) == ArmStatus::fault);
  arm.emergency_stop();
  CHECK_FALSE(arm.enabled());
  CHECK(arm.last_command().isZero());
}
