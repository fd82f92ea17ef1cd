// SimulatedArm behind hal::Arm: the camera follows a held twist, joint limits stop it, commands
// are checked, the emergency stop holds until enable(), and without commands it stops by itself.
#include <cmath>
#include <stdexcept>

#include <Eigen/SVD>
#include <catch2/catch.hpp>

#include "vservo/common/se3.hpp"
#include "vservo/hal/simulated_arm.hpp"

using namespace vservo;
using namespace vservo::hal;
using hal::ArmStatus;

namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;

hal::CameraTwist camera_twist(float vx, float vy, float vz, float wx, float wy, float wz) {
  hal::CameraTwist t;
  t << vx, vy, vz, wx, wy, wz;
  return t;
}

hal::JointVector joint_velocity(int joint, float speed) {
  hal::JointVector v = hal::JointVector::Zero();
  v(joint) = speed;
  return v;
}

// Translation and rotation distance between two poses.
double translation_error(const Pose<double>& a, const Pose<double>& b) {
  return (a.translation() - b.translation()).norm();
}
double rotation_error(const Pose<double>& a, const Pose<double>& b) {
  return theta_u<double>(a.linear().transpose() * b.linear()).norm();
}

// For the tests that hold one command for seconds: the command watchdog out of the way.
ArmParameters held_command_parameters() {
  ArmParameters p = viper850_parameters();
  p.command_timeout = 1e3;
  return p;
}

}  // namespace

TEST_CASE("camera_follows_a_held_twist_along_the_exponential") {
  // Holding ξ (camera frame) for t must give ᵇMc(t) = ᵇMc(0) · exp(ξ t), the convention of se3.hpp
  // and FakeArm (cMo(t) = exp(ξ t)⁻¹ cMo(0)). RK4 on q̇ = J(q)⁻¹ ξ with 1 ms sub-steps has a
  // local error ~ h⁵ |q⁽⁵⁾|, far below rounding: measured 5e-16 m and 1.3e-15 rad after 0.5 s; the
  // bound 1e-11 leaves room for other compilers and is still 10⁶ below forward Euler at the same
  // 1 ms sub-step (measured 8e-6 m, 2.4e-5 rad).
  SimulatedArm arm(held_command_parameters(), viper850_parameters().home);
  REQUIRE(arm.enable() == ArmStatus::ok);
  const hal::CameraTwist command = camera_twist(0.05F, -0.04F, 0.03F, 0.1F, -0.2F, 0.15F);
  const Twist<double> xi = command.cast<double>();
  const Pose<double> start = arm.base_M_camera();
  const Pose<double> object = start * Pose<double>(Eigen::Translation3d(0.0, 0.0, 0.5));
  REQUIRE(arm.command_camera_velocity(command) == ArmStatus::ok);
  for (int k = 0; k < 25; ++k) arm.advance(0.02);
  const Pose<double> expected = start * twist_exp<double>(xi * 0.5);
  CHECK(translation_error(arm.base_M_camera(), expected) < 1e-11);
  CHECK(rotation_error(arm.base_M_camera(), expected) < 1e-11);
  // The same statement in FakeArm's terms, for an object 0.5 m in front of the starting camera.
  const Pose<double> cMo = arm.base_M_camera().inverse() * object;
  const Pose<double> fake_cMo = twist_exp<double>(xi * 0.5).inverse() * (start.inverse() * object);
  CHECK(translation_error(cMo, fake_cMo) < 1e-11);
}

TEST_CASE("joint_state_reports_position_and_applied_velocity") {
  SimulatedArm arm(held_command_parameters(), viper850_parameters().home);
  arm.enable();
  REQUIRE(arm.command_joint_velocity(joint_velocity(0, 0.2F)) == ArmStatus::ok);
  arm.advance(0.5);
  hal::JointState state;
  REQUIRE(arm.read_joint_state(state) == ArmStatus::ok);
  // float storage: 1e-7 relative of ≤ 4 rad.
  CHECK(std::abs(state.position(0) - 0.1F) < 1e-6F);
  CHECK(state.velocity(0) == 0.2F);
  CHECK((arm.joint_positions() - arm.parameters().home).cwiseAbs().maxCoeff() == Approx(0.1).epsilon(1e-6));
}

TEST_CASE("joint_velocity_commands_are_scaled_to_the_joint_speed_limits") {
  // ViSP's saturation in joint space: one factor for all joints, the direction kept.
  SimulatedArm arm(viper850_parameters(), viper850_parameters().home);
  arm.enable();
  hal::JointVector v;
  v << 4.0F, -2.0F, 1.0F, 0.0F, 0.0F, 0.0F;
  REQUIRE(arm.command_joint_velocity(v) == ArmStatus::ok);
  const Vector6d applied = arm.joint_velocity();
  CHECK(applied(0) == Approx(arm.parameters().max_joint_speed(0)).epsilon(1e-12));
  CHECK((applied.normalized() - v.cast<double>().normalized()).norm() < 1e-12);
}

TEST_CASE("a_joint_driven_to_its_limit_stops_there_and_the_next_command_reports_limit") {
  // Joint 5 from 100° at 0.5 rad/s toward +120° (0.349 rad away): the look-ahead allows the command
  // (100° + 0.5 · 0.02 rad is inside); one 1 s advance would overshoot; the arm stops with joint 5
  // exactly at its limit and the others moved by the same fraction of the sub-step (none here).
  ArmParameters p = viper850_parameters();
  p.command_timeout = 1e3;  // one command held for seconds: the command watchdog out of the way
  Vector6d q0 = p.home;
  q0(4) = 100.0 * kDegree;
  SimulatedArm arm(p, q0);
  arm.enable();
  hal::JointVector v = joint_velocity(4, 0.5F);
  v(0) = 0.1F;
  REQUIRE(arm.command_joint_velocity(v) == ArmStatus::ok);
  arm.advance(1.0);
  CHECK(arm.joint_positions()(4) == Approx(p.joint_upper(4)).margin(1e-15));
  // Joint 1 moved 0.1/0.5 of joint 5's travel (the same fraction of the sub-step; 1e-6 covers the
  // float command's rounding).
  CHECK((arm.joint_positions()(0) - q0(0)) == Approx((p.joint_upper(4) - q0(4)) * 0.2).epsilon(1e-6));
  CHECK(arm.joint_velocity() == Vector6d::Zero());
  CHECK(arm.stopped_at_limit());
  const Vector6d at_limit = arm.joint_positions();
  arm.advance(0.1);
  CHECK(arm.joint_positions() == at_limit);
  // The next command, whatever it is, reports the limit and does not move the arm.
  CHECK(arm.command_joint_velocity(joint_velocity(4, -0.1F)) == ArmStatus::limit);
  arm.advance(0.1);
  CHECK(arm.joint_positions() == at_limit);
  // Later commands are judged afresh: away from the limit is fine, into it is refused.
  CHECK(arm.command_joint_velocity(joint_velocity(4, 0.1F)) == ArmStatus::limit);
  CHECK(arm.command_joint_velocity(joint_velocity(4, -0.1F)) == ArmStatus::ok);
  arm.advance(0.1);
  CHECK(arm.joint_positions()(4) < p.joint_upper(4));
}

TEST_CASE("a_command_that_would_cross_a_limit_within_the_lookahead_is_refused") {
  // 3 mrad below the limit, 0.5 rad/s for the 0.02 s look-ahead would travel 10 mrad: refused, the
  // arm stops; 0.1 rad/s (2 mrad) is accepted.
  ArmParameters p = viper850_parameters();
  Vector6d q0 = p.home;
  q0(4) = p.joint_upper(4) - 0.003;
  SimulatedArm arm(p, q0);
  arm.enable();
  REQUIRE(arm.command_joint_velocity(joint_velocity(4, 0.1F)) == ArmStatus::ok);
  CHECK(arm.command_joint_velocity(joint_velocity(4, 0.5F)) == ArmStatus::limit);
  CHECK(arm.joint_velocity() == Vector6d::Zero());
  arm.advance(0.1);
  CHECK(arm.joint_positions() == q0);
  CHECK(arm.command_joint_velocity(joint_velocity(4, 0.1F)) == ArmStatus::ok);
}

TEST_CASE("a_camera_twist_that_drives_a_joint_into_its_limit_stops_the_arm_at_it") {
  // From q5 = 100°, the camera twist that opens joint 5 at 0.3 rad/s, held: joint 5 reaches +120°
  // after about 1.2 s (the other joints drift as the twist is re-resolved); the arm stops with
  // some joint exactly at a limit, inside every other one, and reports it.
  ArmParameters p = viper850_parameters();
  p.command_timeout = 1e3;  // one command held for seconds: the command watchdog out of the way
  Vector6d q0 = p.home;
  q0(4) = 100.0 * kDegree;
  SimulatedArm arm(p, q0);
  arm.enable();
  const Matrix6d j = arm.kinematics().camera_jacobian(q0);
  const Twist<double> xi = j * joint_velocity(4, 0.3F).cast<double>();
  REQUIRE(arm.command_camera_velocity(xi.cast<float>()) == ArmStatus::ok);
  for (int k = 0; k < 200 && !arm.stopped_at_limit(); ++k) arm.advance(0.02);
  REQUIRE(arm.stopped_at_limit());
  const Vector6d q = arm.joint_positions();
  CHECK(((q.array() >= p.joint_lower.array()) && (q.array() <= p.joint_upper.array())).all());
  CHECK(((q - p.joint_upper).cwiseAbs().minCoeff() < 1e-12 || (q - p.joint_lower).cwiseAbs().minCoeff() < 1e-12));
  CHECK(arm.command_camera_velocity(xi.cast<float>()) == ArmStatus::limit);
}

TEST_CASE("emergency_stop_zeroes_velocity_and_refuses_motion_until_enabled") {
  SimulatedArm arm(viper850_parameters(), viper850_parameters().home);
  const hal::CameraTwist command = camera_twist(0.02F, 0.0F, 0.0F, 0.0F, 0.0F, 0.1F);
  CHECK(arm.command_camera_velocity(command) == ArmStatus::not_enabled);  // safe by default
  arm.enable();
  REQUIRE(arm.command_camera_velocity(command) == ArmStatus::ok);
  arm.advance(0.1);
  arm.emergency_stop();
  CHECK_FALSE(arm.enabled());
  CHECK(arm.joint_velocity() == Vector6d::Zero());
  const Vector6d stopped = arm.joint_positions();
  arm.advance(0.5);
  CHECK(arm.joint_positions() == stopped);
  CHECK(arm.command_camera_velocity(command) == ArmStatus::not_enabled);
  CHECK(arm.command_joint_velocity(joint_velocity(0, 0.1F)) == ArmStatus::not_enabled);
  arm.advance(0.5);
  CHECK(arm.joint_positions() == stopped);
  // enable() starts from rest: nothing moves until a new command.
  REQUIRE(arm.enable() == ArmStatus::ok);
  arm.advance(0.5);
  CHECK(arm.joint_positions() == stopped);
  CHECK(arm.command_camera_velocity(command) == ArmStatus::ok);
  arm.advance(0.1);
  CHECK(arm.joint_positions() != stopped);
}

TEST_CASE("non_finite_commands_are_invalid") {
  SimulatedArm arm(viper850_parameters(), viper850_parameters().home);
  arm.enable();
  CHECK(arm.command_camera_velocity(camera_twist(0.0F, NAN, 0.0F, 0.0F, 0.0F, 0.0F)) == ArmStatus::invalid_command);
  CHECK(arm.command_joint_velocity(joint_velocity(2, INFINITY)) == ArmStatus::invalid_command);
}

TEST_CASE("at_the_wrist_singularity_an_unrealisable_twist_returns_singular_and_moves_boundedly") {
  ArmParameters p = viper850_parameters();
  Vector6d q0 = p.home;
  q0(4) = 0.0;
  SimulatedArm arm(p, q0);
  arm.enable();
  const Eigen::JacobiSVD<Matrix6d> svd(arm.kinematics().camera_jacobian(q0), Eigen::ComputeFullU);
  const Twist<double> unreachable = 0.1 * svd.matrixU().col(5);
  CHECK(arm.command_camera_velocity(unreachable.cast<float>()) == ArmStatus::singular);
  CHECK((arm.joint_velocity().cwiseAbs().array() <= p.max_joint_speed.array()).all());
  arm.advance(0.1);
  CHECK(arm.joint_positions().allFinite());
}

TEST_CASE("construction_rejects_a_start_outside_the_limits_and_bad_parameters") {
  ArmParameters p = viper850_parameters();
  Vector6d q0 = p.home;
  q0(1) = 50.0 * kDegree;  // joint 2's upper limit is 45°
  CHECK_THROWS_AS(SimulatedArm(p, q0), std::invalid_argument);
  p.max_joint_speed(2) = -1.0;
  CHECK_THROWS_AS(SimulatedArm(p, p.home), ArmParameterError);
}

TEST_CASE("advance_rejects_a_negative_or_non_finite_or_endless_dt") {
  SimulatedArm arm(viper850_parameters(), viper850_parameters().home);
  CHECK_THROWS_AS(arm.advance(-0.01), std::invalid_argument);
  CHECK_THROWS_AS(arm.advance(NAN), std::invalid_argument);
  CHECK_THROWS_AS(arm.advance(1e9), std::invalid_argument);
  CHECK_NOTHROW(arm.advance(0.0));
}

// The arm's own command watchdog: the controller may die, the arm must not keep moving.
TEST_CASE("an_arm_left_without_commands_stops_by_itself_at_the_command_timeout") {
  const ArmParameters parameters = viper850_parameters();
  REQUIRE(parameters.command_timeout == Approx(0.25));
  SimulatedArm arm(parameters, parameters.home);
  REQUIRE(arm.enable() == ArmStatus::ok);
  const float speed = 0.2F;  // rad/s on joint 1
  // Commanded every 20 ms: it moves on, whatever the total time.
  for (int k = 0; k < 50; ++k) {
    REQUIRE(arm.command_joint_velocity(joint_velocity(0, speed)) == ArmStatus::ok);
    arm.advance(0.02);
  }
  CHECK(arm.joint_positions()(0) == Approx(parameters.home(0) + 1.0 * speed).margin(1e-9));
  CHECK(arm.command_watchdog_stops() == 0);
  // Then silence: it moves until the timeout since the last command exactly (0.25 s, 0.02 of them
  // already advanced above, across advance calls), then stops.
  const double before = arm.joint_positions()(0);
  const double moving = parameters.command_timeout - 0.02;
  for (int k = 0; k < 40; ++k) arm.advance(0.02);
  CHECK(arm.joint_positions()(0) == Approx(before + moving * speed).margin(1e-9));
  CHECK(arm.joint_velocity().isZero());
  CHECK(arm.command_watchdog_stops() == 1);
  CHECK_FALSE(arm.enabled());
  // Stopped as by an emergency stop: no command moves it until it is enabled again.
  CHECK(arm.command_joint_velocity(joint_velocity(0, speed)) == ArmStatus::not_enabled);
  REQUIRE(arm.enable() == ArmStatus::ok);
  REQUIRE(arm.command_joint_velocity(joint_velocity(0, speed)) == ArmStatus::ok);
  arm.advance(0.1);
  CHECK(arm.joint_positions()(0) == Approx(before + (moving + 0.1) * speed).margin(1e-9));
}

TEST_CASE("a_command_timeout_that_is_not_positive_is_refused") {
  ArmParameters parameters = viper850_parameters();
  for (double bad : {0.0, -1.0, std::nan("")}) {
    parameters.command_timeout = bad;
    CHECK_THROWS_AS(SimulatedArm(parameters, parameters.home), ArmParameterError);
  }
}
