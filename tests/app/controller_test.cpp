// The controller application against the loopback bus, with a scripted host/tracker on the other
// node and a fake arm that moves the camera as commanded: enable → servo → converge (moment and
// 2½D servo, double, float and the fixed-point scalar); watchdog → fault → zero velocity; clear → idle; bad frames counted
// and ignored; every other fault path latched with zero velocity in the step it is raised.
#include <catch2/catch.hpp>

#include <cmath>

#include "allocation_counter.hpp"
#include "fake_arm.hpp"
#include "planar_scene.hpp"
#include "scripted_host.hpp"
#include "vservo/app/controller.hpp"
#include "vservo/app/controller_scalar.hpp"
#include "vservo/hal/seeded_random_source.hpp"
#include "vservo/hal/simulated_clock.hpp"

using namespace vservo;
using protocol::CommandCode;
using protocol::FaultCode;
using protocol::ServoMode;

namespace {

const Pose<double> kDesired = test::camera_pose(0.5);
const Pose<double> kStart = test::camera_pose(0.56, {0.12, -0.1, 0.35}, 0.03, -0.02);
constexpr double kDt = 0.01;

double translation_error(const Pose<double>& a, const Pose<double>& b) {
  return (a.translation() - b.translation()).norm();
}
double rotation_error_deg(const Pose<double>& a, const Pose<double>& b) {
  return theta_u(Eigen::Matrix3d(a.linear() * b.linear().transpose())).norm() * 180.0 / M_PI;
}

template <typename S>
struct Rig {
  hal::SimulatedClock clock{1000000};
  hal::LoopbackBus bus{clock};
  hal::LoopbackNode controller_node{bus};
  test::FakeArm arm;
  test::ScriptedHost host{bus};
  hal::SeededRandomSource random{7};
  app::Controller<S> controller;
  std::vector<Eigen::Vector2d> object = test::complex_shape();

  // The controller with the tests' key, and (unless told not to) the host's session with it open:
  // the request, one step at the start time, the announcement; a period passes.
  explicit Rig(const Pose<double>& start = kStart, const app::ControllerConfig<S>& config = test::with_test_key<S>(),
               bool open_session = true)
      : arm(start), controller(controller_node, arm, clock, random, config) {
    if (open_session) this->open_session();
  }
  void open_session() {
    host.open_session([this] { controller.step(); });
    clock.advance(static_cast<std::uint64_t>(kDt * 1e6));
  }

  void configure_moments(double gain = 2.0) {
    host.select_mode(ServoMode::moments);
    host.set_target(0.5, 1e-4, 10, 3);
    host.set_gain(gain);
    host.desired_moments(test::image_polygon_moments(kDesired, object));
    period(false);
  }

  // One control period: the tracker measures, the controller steps, the arm moves.
  void period(bool measure = true) {
    if (measure) host.moments(test::image_polygon_moments(arm.camera_to_object(), object));
    controller.step();
    arm.advance(kDt);
    clock.advance(static_cast<std::uint64_t>(kDt * 1e6));
    host.receive();
  }

  int run_until_converged(int max_periods) {
    for (int k = 0; k < max_periods; ++k) {
      period();
      if (controller.state() == protocol::SupervisorState::converged) return k + 1;
      if (controller.state() == protocol::SupervisorState::fault) return -1;
    }
    return 0;
  }
};

// The fault `expected` was raised in the step just run, and that very step commanded zero velocity
// to the arm and published both the fault and the zero velocity on the bus (docs/safety.md).
template <typename S>
void check_stopped_in_this_step(Rig<S>& rig, FaultCode expected) {
  CHECK(rig.controller.fault() == expected);
  CHECK(rig.controller.velocity().isZero());
  CHECK(rig.arm.last_command().isZero());
  CHECK(rig.host.heartbeat_fault == expected);
  CHECK(rig.host.velocity.isZero());
}

// Servoing and moving: the precondition of a fault test's "in this step".
template <typename S>
void require_moving(Rig<S>& rig) {
  REQUIRE(rig.controller.state() == protocol::SupervisorState::servoing);
  REQUIRE_FALSE(rig.arm.last_command().isZero());
  REQUIRE_FALSE(rig.host.velocity.isZero());
}

}  // namespace

TEMPLATE_TEST_CASE("controller_enable_servo_converge_with_moments", "", double, float, app::FixedScalar) {
  Rig<TestType> rig;
  rig.configure_moments();
  CHECK(rig.controller.state() == protocol::SupervisorState::idle);
  for (int k = 0; k < 5; ++k) rig.period();
  CHECK(rig.arm.last_command().isZero());  // measurements alone never move the arm
  rig.host.command(CommandCode::enable);
  rig.period();
  REQUIRE(rig.controller.state() == protocol::SupervisorState::servoing);
  const int periods = rig.run_until_converged(1500);
  INFO("converged after " << periods << " periods");
  REQUIRE(periods > 0);
  CHECK(rig.host.heartbeat_state == protocol::SupervisorState::converged);
  // 10 steps below ‖e‖ = 1e-4: the pose is within the closed loop's targets (1 mm, 0.1°).
  CHECK(translation_error(rig.arm.camera_to_object(), kDesired) < 1e-3);
  CHECK(rotation_error_deg(rig.arm.camera_to_object(), kDesired) < 0.1);
  CHECK(rig.controller.counters().rx.crc_errors == 0);
  CHECK(rig.host.velocities > 0);
}

// The watchdog counts a measurement's age from its arrival on the bus (the backend's stamp), with
// half a period of margin: W = 1 tolerates one silent step after a measurement that arrived just
// before the step that drained it, but not after one that arrived half a period earlier — then
// 1½ periods have passed at the first silent step. This bounds the reaction to the last
// measurement by W + 1½ periods whatever the phase between tracker and controller.
TEST_CASE("controller_watchdog_counts_the_age_of_a_measurement_from_its_arrival") {
  const std::uint64_t period_us = static_cast<std::uint64_t>(kDt * 1e6);
  for (const bool early : {false, true}) {
    Rig<double> rig;
    rig.host.select_mode(ServoMode::moments);
    rig.host.set_target(0.5, 1e-4, 10, 1);
    rig.host.set_gain(2.0);
    rig.host.desired_moments(test::image_polygon_moments(kDesired, rig.object));
    rig.period(false);
    rig.host.command(CommandCode::enable);
    for (int k = 0; k < 5; ++k) rig.period();
    REQUIRE(rig.controller.state() == protocol::SupervisorState::servoing);
    // The last measurement: stamped at the drain (late) or half a period before it (early).
    if (early) rig.clock.advance(period_us / 2);
    rig.host.moments(test::image_polygon_moments(rig.arm.camera_to_object(), rig.object));
    if (early) rig.clock.set(rig.clock.now_us() + period_us / 2);
    rig.controller.step();
    rig.clock.advance(period_us);
    REQUIRE(rig.controller.state() == protocol::SupervisorState::servoing);
    int silent = 0;
    while (rig.controller.state() != protocol::SupervisorState::fault && silent < 5) {
      rig.controller.step();
      rig.clock.advance(period_us);
      ++silent;
    }
    CAPTURE(early);
    CHECK(silent == (early ? 1 : 2));
    CHECK(rig.controller.fault() == FaultCode::stale_measurement);
  }
}

// The enabling step prepares the reference (66 SVDs: long on a small target or under emulation),
// and the port may do its own work after it: none of that is time the tracker had, so the grace
// of the first image counts from the next step, however long the enabling one took. That grace is
// first_measurement_grace_us (0.5 s, longer than W + ½ periods): the host images only once it has
// seen the controller servoing. Nothing moves meanwhile.
TEST_CASE("controller_first_image_keeps_its_whole_grace_after_a_long_enabling_step") {
  Rig<double> rig;
  rig.configure_moments();
  rig.host.command(CommandCode::enable);
  rig.controller.step();  // the enabling step
  const auto period_us = static_cast<std::uint64_t>(kDt * 1e6);
  rig.clock.advance(5 * period_us);  // it, and the port's work after it, took five periods
  rig.controller.step();
  CHECK(rig.controller.state() == protocol::SupervisorState::servoing);
  // Still a watchdog: silent for the grace from that step, the fault comes at its end.
  const auto grace_periods = static_cast<int>(rig.controller.config().first_measurement_grace_us / period_us);
  int silent = 0;
  while (rig.controller.state() != protocol::SupervisorState::fault && silent < 2 * grace_periods) {
    CHECK(rig.arm.last_command().isZero());
    rig.clock.advance(period_us);
    rig.controller.step();
    ++silent;
  }
  CHECK(silent == grace_periods);
  CHECK(rig.controller.fault() == FaultCode::stale_measurement);
}

TEST_CASE("controller_watchdog_after_the_first_measurement_is_w_periods_again") {
  // The first measurement's grace is its own: once one came, W periods of silence fault.
  Rig<double> rig;
  rig.configure_moments();
  rig.host.command(CommandCode::enable);
  rig.period(false);
  const auto period_us = static_cast<std::uint64_t>(kDt * 1e6);
  rig.clock.advance(30 * period_us);  // within the grace: still servoing, not moving
  rig.period(false);
  REQUIRE(rig.controller.state() == protocol::SupervisorState::servoing);
  CHECK(rig.arm.last_command().isZero());
  rig.period();  // the first measurement
  REQUIRE(rig.controller.state() == protocol::SupervisorState::servoing);
  int silent = 0;
  while (rig.controller.state() != protocol::SupervisorState::fault && silent < 10) {
    rig.period(false);
    ++silent;
  }
  CHECK(silent == 4);
  CHECK(rig.controller.fault() == FaultCode::stale_measurement);
}

TEST_CASE("controller_watchdog_faults_with_zero_velocity_and_clear_returns_to_idle") {
  Rig<double> rig;
  rig.configure_moments();
  rig.host.command(CommandCode::enable);
  for (int k = 0; k < 20; ++k) rig.period();
  REQUIRE(rig.controller.state() == protocol::SupervisorState::servoing);
  REQUIRE_FALSE(rig.arm.last_command().isZero());
  // The tracker falls silent: 3 periods of grace (watchdog_periods = 3), a fault in the next step.
  int silent = 0;
  while (rig.controller.state() != protocol::SupervisorState::fault && silent < 10) {
    rig.period(false);
    ++silent;
  }
  CHECK(silent == 4);
  check_stopped_in_this_step(rig, FaultCode::stale_measurement);
  CHECK(rig.controller.counters().stale_measurements == 1);
  // Latched: measurements coming back do not restart motion.
  for (int k = 0; k < 5; ++k) rig.period();
  CHECK(rig.controller.state() == protocol::SupervisorState::fault);
  CHECK(rig.arm.last_command().isZero());
  rig.host.command(CommandCode::clear_fault);
  rig.period();
  CHECK(rig.controller.state() == protocol::SupervisorState::idle);
  CHECK(rig.controller.fault() == FaultCode::none);
}

TEST_CASE("controller_counts_and_ignores_bad_frames_and_still_converges") {
  Rig<double> rig;
  rig.configure_moments();
  rig.host.command(CommandCode::enable);
  int injected_crc = 0;
  int converged_at = 0;
  for (int k = 0; k < 1500 && converged_at == 0; ++k) {
    const MomentSet<double> m = test::image_polygon_moments(rig.arm.camera_to_object(), rig.object);
    if (k % 10 == 3) {  // a frame with a flipped bit
      protocol::EncodedSample bad = protocol::encode_moments(protocol::message(protocol::kMomentSample), m, 0);
      bad.frames[4].data[3] = static_cast<std::uint8_t>(bad.frames[4].data[3] ^ 0x40U);
      rig.host.send_raw(bad.frames[4]);
      ++injected_crc;
    }
    if (k % 10 == 5) {  // garbage on an identifier nobody uses, and a frame of the wrong length
      protocol::CanFrame garbage;
      garbage.id = 0x555;
      garbage.length = 8;
      rig.host.send_raw(garbage);
      protocol::CanFrame short_frame;
      short_frame.id = protocol::id_of(protocol::kMomentSample);
      short_frame.length = 3;
      rig.host.send_raw(short_frame);
    }
    rig.period();
    if (rig.controller.state() == protocol::SupervisorState::converged) converged_at = k;
    REQUIRE(rig.controller.state() != protocol::SupervisorState::fault);
  }
  REQUIRE(converged_at > 0);
  const auto& rx = rig.controller.counters().rx;
  CHECK(rx.crc_errors == static_cast<std::uint32_t>(injected_crc));
  // With acceptance filters the garbage identifier never reaches the controller; the short frame
  // on a listened identifier does and is counted.
  CHECK(rx.unknown_id == 0);
  CHECK(rx.wrong_length > 0);
  CHECK(translation_error(rig.arm.camera_to_object(), kDesired) < 1e-3);
}

TEST_CASE("controller_counts_unknown_identifiers_without_filters") {
  app::ControllerConfig<double> config = test::with_test_key<double>();
  config.install_filters = false;
  Rig<double> rig(kStart, config);
  protocol::CanFrame garbage;
  garbage.id = 0x555;
  garbage.length = 8;
  rig.host.send_raw(garbage);
  rig.period(false);
  CHECK(rig.controller.counters().rx.unknown_id == 1);
}

TEST_CASE("controller_rejects_repeated_and_jumping_measurement_counters") {
  Rig<double> rig;
  rig.configure_moments();
  const MomentSet<double> m = test::image_polygon_moments(rig.arm.camera_to_object(), rig.object);
  const auto& spec = protocol::message(protocol::kMomentSample);
  // Authentic samples (fresh, good MACs) whose alive counters repeat or jump: the E2E check still
  // refuses them.
  const auto send = [&](std::uint8_t counter) {
    REQUIRE(rig.host.link().send_encoded(protocol::kMomentSample, protocol::encode_moments(spec, m, counter)).ok());
  };
  send(3);
  send(3);  // repeated
  send(9);  // jump of 6 > max delta 2
  protocol::EncodedSample partial = protocol::encode_moments(spec, m, 10);
  partial.frame_count = 7;  // the rest never comes
  rig.host.send_frames(partial);
  send(11);
  rig.period(false);
  const auto& rx = rig.controller.counters().rx;
  CHECK(rx.counter_repeats == 1);
  CHECK(rx.counter_jumps == 1);
  CHECK(rx.partial_samples == 1);
  CHECK(rx.samples_ok >= 2);
}

TEST_CASE("controller_enable_without_reference_is_a_fault") {
  Rig<double> rig;
  rig.host.command(CommandCode::enable);
  rig.period(false);
  CHECK(rig.controller.state() == protocol::SupervisorState::fault);
  check_stopped_in_this_step(rig, FaultCode::not_configured);
}

// The fixed-point controller has no plane-pose law (moment_servo.hpp): enabled with it, it says so
// (law_not_offered, not the missing reference's fault) and commands zero in that step, where the
// double controller servos the same selection; cleared, and given the decoupled law, it servos.
namespace {

template <typename S>
void enable_with_the_plane_pose_law(Rig<S>& rig) {
  rig.configure_moments();
  rig.host.select_plane_pose_law();
  rig.period();
  rig.host.command(CommandCode::enable);
  rig.period();
}

}  // namespace

TEST_CASE("fixed_point_controller_enabled_with_the_plane_pose_law_faults_with_law_not_offered") {
  Rig<double> floating;
  enable_with_the_plane_pose_law(floating);
  CHECK(floating.controller.state() == protocol::SupervisorState::servoing);

  Rig<app::FixedScalar> rig;
  enable_with_the_plane_pose_law(rig);
  CHECK(rig.controller.state() == protocol::SupervisorState::fault);
  check_stopped_in_this_step(rig, FaultCode::law_not_offered);

  rig.host.command(CommandCode::clear_fault);
  rig.period();
  rig.host.select_mode(ServoMode::moments);
  rig.period();
  rig.host.command(CommandCode::enable);
  rig.period();
  CHECK(rig.controller.state() == protocol::SupervisorState::servoing);
}

TEST_CASE("controller_stop_is_an_emergency_stop") {
  Rig<double> rig;
  rig.configure_moments();
  rig.host.command(CommandCode::enable);
  for (int k = 0; k < 10; ++k) rig.period();
  require_moving(rig);
  rig.host.command(CommandCode::stop);
  rig.period();
  check_stopped_in_this_step(rig, FaultCode::emergency_stop);
  CHECK(rig.arm.emergency_stops() == 1);
  CHECK_FALSE(rig.arm.enabled());
}

TEST_CASE("controller_faults_on_joint_limits_arm_failures_bus_off_and_lost_tracking") {
  SECTION("joint outside its limits") {
    Rig<double> rig;
    rig.configure_moments();
    rig.host.command(CommandCode::enable);
    rig.period();
    require_moving(rig);
    rig.arm.joints.position(2) = 7.0F;
    rig.period();
    check_stopped_in_this_step(rig, FaultCode::joint_limit);
  }
  SECTION("joint too fast") {
    Rig<double> rig;
    rig.configure_moments();
    rig.host.command(CommandCode::enable);
    rig.period();
    require_moving(rig);
    rig.arm.joints.velocity(4) = -3.5F;
    rig.period();
    check_stopped_in_this_step(rig, FaultCode::joint_limit);
  }
  SECTION("arm refuses the command") {
    Rig<double> rig;
    rig.configure_moments();
    rig.host.command(CommandCode::enable);
    rig.period();
    require_moving(rig);
    rig.arm.fail_commands_with = hal::ArmStatus::singular;
    rig.period();
    check_stopped_in_this_step(rig, FaultCode::arm_fault);
  }
  SECTION("arm refuses to enable") {
    Rig<double> rig;
    rig.configure_moments();
    rig.arm.fail_enable_with = hal::ArmStatus::fault;
    rig.host.command(CommandCode::enable);
    rig.period();
    check_stopped_in_this_step(rig, FaultCode::arm_fault);
  }
  SECTION("bus-off") {
    Rig<double> rig;
    rig.configure_moments();
    rig.host.command(CommandCode::enable);
    rig.period();
    require_moving(rig);
    rig.controller_node.set_state(hal::BusState::bus_off);
    rig.period();
    // Its frames may not reach the bus: the arm and the controller's state are what counts.
    CHECK(rig.controller.fault() == FaultCode::bus_off);
    CHECK(rig.controller.velocity().isZero());
    CHECK(rig.arm.last_command().isZero());
  }
  SECTION("transmit queue that stays full") {
    // Frames that never leave: W steps tolerated (a measurement stream's silence), then bus-off.
    Rig<double> rig;
    rig.configure_moments();
    rig.host.command(CommandCode::enable);
    rig.period();
    require_moving(rig);
    rig.controller_node.set_send_status(hal::SendStatus::queue_full);
    const int tolerated = rig.controller.config().watchdog_periods;
    for (int k = 0; k < tolerated + 1; ++k) {
      rig.period();
      REQUIRE(rig.controller.state() == protocol::SupervisorState::servoing);
    }
    rig.period();
    CHECK(rig.controller.fault() == FaultCode::bus_off);
    CHECK(rig.controller.velocity().isZero());
    CHECK(rig.arm.last_command().isZero());
    CHECK(rig.controller.counters().send_failures > 0);
    // The queue drains: the fault is on the bus, and stays latched.
    rig.controller_node.set_send_status(hal::SendStatus::ok);
    rig.period();
    CHECK(rig.host.heartbeat_fault == FaultCode::bus_off);
    CHECK(rig.host.velocity.isZero());
    CHECK(rig.controller.state() == protocol::SupervisorState::fault);
  }
  SECTION("tracker reports lost") {
    Rig<double> rig;
    rig.configure_moments();
    rig.host.command(CommandCode::enable);
    rig.period();
    require_moving(rig);
    rig.host.tracking(protocol::TrackingState::lost);
    rig.period();
    check_stopped_in_this_step(rig, FaultCode::tracking_lost);
  }
  SECTION("interaction matrix worse conditioned than allowed") {
    Rig<double> rig;
    rig.configure_moments();
    rig.host.set_limits(0.2, 0.7, 1.0);  // only a perfectly conditioned L̂ would pass
    rig.host.command(CommandCode::enable);
    rig.period();
    rig.period();
    check_stopped_in_this_step(rig, FaultCode::ill_conditioned);
  }
  SECTION("measurement whose features are undefined") {
    Rig<double> rig;
    rig.configure_moments();
    rig.host.command(CommandCode::enable);
    rig.period();
    require_moving(rig);
    const Pose<double> facing = test::camera_pose(0.5);
    rig.host.moments(test::image_polygon_moments(facing, test::rectangle(0.05, 0.05)));  // a square: no α
    rig.controller.step();
    rig.host.receive();
    check_stopped_in_this_step(rig, FaultCode::invalid_measurement);
  }
}

TEST_CASE("controller_refuses_invalid_settings_and_settings_while_moving") {
  Rig<double> rig;
  rig.configure_moments();
  const auto refused = [&] { return rig.controller.counters().commands_refused; };
  rig.host.set_gain(0.0);  // λ must be positive
  rig.period(false);
  CHECK(refused() == 1);
  rig.host.select_mode(ServoMode::moments, 3, 3);  // the same invariant twice
  rig.period(false);
  CHECK(refused() == 2);
  rig.host.command(CommandCode::enable);
  rig.period();
  REQUIRE(rig.controller.state() == protocol::SupervisorState::servoing);
  rig.host.set_target(0.8, 1e-4, 10, 3);  // Z* cannot change under a moving arm
  rig.host.desired_moments(test::image_polygon_moments(kStart, rig.object));
  rig.period();
  CHECK(refused() == 4);
  CHECK(rig.controller.config().desired_depth == 0.5);
  rig.host.set_gain(1.0);  // nor the gain, nor the limits
  rig.host.set_limits(0.1, 0.5, 100.0);
  rig.period();
  CHECK(refused() == 6);
  CHECK(rig.controller.config().law.gain.at_zero == Approx(2.0));
  CHECK(rig.controller.config().law.limits.max_translation == Approx(0.3));
}

TEST_CASE("controller_refuses_gain_and_limits_beyond_the_installation_maxima") {
  app::ControllerConfig<double> config = test::with_test_key<double>();
  config.installation.max_gain = 3.0;
  config.installation.max_linear_speed = 0.25;
  config.installation.max_angular_speed = 1.0;
  config.law.limits = {0.2, 0.7};
  Rig<double> rig(kStart, config);
  const auto refused = [&] { return rig.controller.counters().commands_refused; };
  rig.host.set_gain(4.0);                   // above max_gain
  rig.host.set_limits(6.5, 0.5, 100.0);     // 6.5 m/s: above max_linear_speed
  rig.host.set_limits(0.2, 6.5, 100.0);     // 6.5 rad/s: above max_angular_speed
  rig.period(false);
  CHECK(refused() == 3);
  CHECK(rig.controller.config().law.gain.at_zero == Approx(0.5));
  CHECK(rig.controller.config().law.limits.max_translation == Approx(0.2));
  rig.host.set_gain(3.0);  // at the maxima: taken
  rig.host.set_limits(0.25, 1.0, 100.0);
  rig.period(false);
  CHECK(refused() == 3);
  CHECK(rig.controller.config().law.gain.at_zero == Approx(3.0));
  CHECK(rig.controller.config().law.limits.max_rotation == Approx(1.0));
  // A configuration whose own law is beyond its maxima is invalid: the controller stays in fault.
  config.law.gain = AdaptiveGain<double>::constant(3.5);
  Rig<double> beyond(kStart, config);
  beyond.period(false);
  CHECK(beyond.controller.fault() == FaultCode::not_configured);
}

TEMPLATE_TEST_CASE("controller_pose_servo_converges", "", double, app::FixedScalar) {
  Rig<TestType> rig(test::camera_pose(0.7, {0.3, -0.4, 0.6}, 0.06, 0.04));
  rig.host.select_mode(ServoMode::pose);
  rig.host.set_target(0.5, 1e-4, 10, 3);
  rig.host.set_gain(2.0);
  rig.host.pose(protocol::kDesiredPose, kDesired);
  rig.period(false);
  rig.host.command(CommandCode::enable);
  int converged_at = 0;
  for (int k = 0; k < 1500 && converged_at == 0; ++k) {
    rig.host.pose(protocol::kObjectPose, rig.arm.camera_to_object());
    rig.period(false);
    if (rig.controller.state() == protocol::SupervisorState::converged) converged_at = k;
    REQUIRE(rig.controller.state() != protocol::SupervisorState::fault);
  }
  REQUIRE(converged_at > 0);
  CHECK(translation_error(rig.arm.camera_to_object(), kDesired) < 1e-3);
  CHECK(rotation_error_deg(rig.arm.camera_to_object(), kDesired) < 0.1);
}

TEST_CASE("controller_pose_servo_refuses_a_poor_pose") {
  Rig<double> rig;
  rig.host.select_mode(ServoMode::pose);
  rig.host.pose(protocol::kDesiredPose, kDesired);
  rig.period(false);
  rig.host.command(CommandCode::enable);
  rig.host.pose(protocol::kObjectPose, rig.arm.camera_to_object(), 0.1);  // 10% inliers
  rig.period(false);
  check_stopped_in_this_step(rig, FaultCode::invalid_measurement);
}

TEST_CASE("controller_step_never_allocates") {
  Rig<double> rig;
  rig.configure_moments();
  rig.host.command(CommandCode::enable);
  rig.period();
  for (int k = 0; k < 50; ++k) {
    rig.host.moments(test::image_polygon_moments(rig.arm.camera_to_object(), rig.object));
    test::g_allocations = 0;
    test::g_count_allocations = true;
    rig.controller.step();
    test::g_count_allocations = false;
    REQUIRE(test::g_allocations == 0);
    rig.arm.advance(kDt);
    rig.clock.advance(10000);
    rig.host.receive();
  }
}

TEST_CASE("controller_with_an_invalid_configuration_stays_in_fault") {
  // A period of none, under a millisecond or over a second (a flash section programmed wrong).
  const std::uint32_t period_us = GENERATE(0U, app::kMinPeriodUs - 1U, app::kMaxPeriodUs + 1U);
  CAPTURE(period_us);
  app::ControllerConfig<double> config = test::with_test_key<double>();
  config.period_us = period_us;
  Rig<double> rig(kStart, config);
  rig.period(false);
  CHECK(rig.controller.fault() == FaultCode::not_configured);
  rig.host.command(CommandCode::clear_fault);
  rig.period(false);
  CHECK(rig.controller.state() == protocol::SupervisorState::fault);
}

TEST_CASE("controller_configuration_takes_the_period_bounds_themselves") {
  app::ControllerConfig<double> config = test::with_test_key<double>();
  for (const std::uint32_t period_us : {app::kMinPeriodUs, app::kMaxPeriodUs}) {
    config.period_us = period_us;
    CHECK(config.valid());
  }
}

#include <cstdio>

#include "vservo/hal/candump_log.hpp"
#include "vservo/hal/replay_bus.hpp"

namespace {
// Records every frame on the loopback wire into a candump log, as `candump -l` would.
struct CandumpTap final : hal::FrameInjector {
  hal::CandumpWriter writer;
  const hal::Clock* clock = nullptr;
  bool on_frame(protocol::CanFrame& frame) override {
    writer.write(hal::ReceivedFrame{frame, clock->now_us()});
    return true;
  }
};
}  // namespace

TEST_CASE("controller_replayed_from_a_candump_log_commands_the_same_velocities") {
  const std::string log_path = "controller_replay_test.log";
  std::vector<protocol::CanFrame> original_velocities;
  {
    Rig<double> rig(kStart, test::with_test_key<double>(), false);
    CandumpTap tap;
    tap.clock = &rig.clock;
    REQUIRE(tap.writer.open(log_path, "vcan0"));
    rig.bus.set_injector(&tap);
    rig.open_session();  // in the log: the replayed controller draws the same session for it
    rig.configure_moments();
    rig.host.command(CommandCode::enable);
    for (int k = 0; k < 200; ++k) rig.period();
    rig.bus.set_injector(nullptr);
  }
  const hal::CandumpLog log = hal::read_candump_log(log_path);
  REQUIRE(log.error.empty());
  std::vector<hal::ReceivedFrame> host_frames;
  for (const hal::ReceivedFrame& f : log.frames) {
    if (f.frame.id == protocol::id_of(protocol::kCameraVelocity)) original_velocities.push_back(f.frame);
    const protocol::MessageSpec* spec = protocol::find_message(f.frame.id);
    REQUIRE(spec != nullptr);
    if (spec->sender != protocol::Node::controller) host_frames.push_back(f);
  }
  REQUIRE(original_velocities.size() >= 2 * 200);

  // A fresh controller fed the host's and tracker's frames from the log, on the same time base.
  hal::SimulatedClock clock(log.frames.front().timestamp_us);
  hal::ReplayBus replay(host_frames, clock, host_frames.front().timestamp_us);
  test::FakeArm arm(kStart);
  hal::SeededRandomSource random{7};  // the original's seed: the same sessions, so the log's MACs hold
  app::Controller<double> controller(replay, arm, clock, random, test::with_test_key<double>());
  const std::size_t original_steps =
      original_velocities.size() / protocol::message(protocol::kCameraVelocity).frame_count;
  for (std::size_t step = 0; step < original_steps + 1; ++step) {  // one more: the log's end is no fault yet
    controller.step();
    clock.advance(static_cast<std::uint64_t>(kDt * 1e6));
  }
  std::vector<protocol::CanFrame> replayed_velocities;
  for (const protocol::CanFrame& f : replay.sent()) {
    if (f.id == protocol::id_of(protocol::kCameraVelocity)) replayed_velocities.push_back(f);
  }
  REQUIRE(replayed_velocities.size() >= original_velocities.size());
  // Same inputs, same code, same order: the very same bytes, counters and CRCs included.
  for (std::size_t k = 0; k < original_velocities.size(); ++k) {
    INFO("velocity frame " << k);
    REQUIRE(replayed_velocities[k] == original_velocities[k]);
  }
  INFO("fault: " << protocol::to_string(controller.fault()) << ", " << original_velocities.size() << " velocities, "
                 << replayed_velocities.size() << " replayed");
  CHECK(controller.state() == protocol::SupervisorState::servoing);
  std::remove(log_path.c_str());
}

TEST_CASE("controller_publishes_telemetry_at_the_catalogue_periods") {
  Rig<double> rig;
  // The session handshake's step published once already (heartbeat due at the start); its
  // CameraVelocity, authenticated in the new session before the announcement of it, was not taken.
  REQUIRE(rig.host.velocities == 0);
  REQUIRE(rig.host.joint_positions == 1);
  REQUIRE(rig.host.heartbeats == 1);
  for (int k = 0; k < 100; ++k) rig.period(false);  // 1 s at 100 Hz, idle, no state change
  CHECK(rig.host.velocities == 100);                // every step
  CHECK(rig.host.joint_positions == 51);            // every 20 ms
  CHECK(rig.host.counters().authentication_failures == 0);
  CHECK(rig.host.heartbeats == 21);                 // every 50 ms
  CHECK(rig.host.crc_errors_reported == 0.0);       // FaultCounters came (once a second)
  CHECK(rig.host.counters().crc_errors == 0);
  CHECK(rig.host.counters().counter_repeats == 0);  // the controller's counters advance by one:
  CHECK(rig.host.counters().samples_lost == 0);     // nothing repeated, nothing skipped
  CHECK(rig.host.counters().counter_jumps == 0);
  rig.host.command(CommandCode::enable);            // enable without reference: a fault
  rig.period(false);
  CHECK(rig.host.heartbeats == 22);  // a state change is published at once
  CHECK(rig.host.heartbeat_fault == FaultCode::not_configured);
}

// --- The bus without the key (docs/safety.md, "What the bus can and cannot do") ------------------

namespace {

// A node on the bus with the public DBC and everything on the wire — the session value announced
// in the clear among it — but not the key: it builds every frame right (lengths, CRC, counters,
// freshness) and authenticates with a key of its own.
class Attacker {
 public:
  Attacker(hal::LoopbackBus& bus, std::uint32_t session) : node_(bus), channel_(protocol::AesKey{0xBA, 0xD}) {
    channel_.set_session(session);
  }

  void send(protocol::MessageIndex index, const protocol::SignalValues<double>& values, std::uint8_t counter) {
    const protocol::MessageSpec& spec = protocol::message(index);
    send_sample(index, protocol::encode_sample(spec, values, counter));
  }
  void send_sample(protocol::MessageIndex index, protocol::EncodedSample sample) {
    const protocol::MessageSpec& spec = protocol::message(index);
    REQUIRE(sample.status == protocol::FrameStatus::ok);
    protocol::authenticate(spec, sample.frames.data(), channel_, freshness_++);
    for (int f = 0; f < sample.frame_count; ++f) node_.send(sample.frames[static_cast<std::size_t>(f)]);
  }
  void command(CommandCode code, std::uint8_t counter) {
    protocol::SignalValues<double> v{};
    v[protocol::kCommandCode] = static_cast<double>(code);
    send(protocol::kControllerCommand, v, counter);
  }
  // A stop as one frame: no authenticator at all.
  void bare_stop(std::uint8_t counter) {
    protocol::SignalValues<double> v{};
    v[protocol::kCommandCode] = static_cast<double>(CommandCode::stop);
    protocol::CanFrame frame;
    REQUIRE(protocol::encode_frame(protocol::message(protocol::kControllerCommand), 0, v, counter, frame) ==
            protocol::FrameStatus::ok);
    node_.send(frame);
  }

 private:
  hal::LoopbackNode node_;
  protocol::SecureChannel channel_;
  std::uint32_t freshness_ = 0;
};

void attack_with_pose_servo_settings(Attacker& attacker, const Pose<double>& fake_pose, std::uint8_t counter) {
  using namespace protocol;
  SignalValues<double> v{};
  v[kSelectServoMode] = static_cast<double>(ServoMode::pose);
  attacker.send(kSelectMode, v, counter);
  v = {};
  v[kGainZero] = 4.0;
  v[kGainInfinity] = 4.0;
  attacker.send(kSetGain, v, counter);
  v = {};
  v[kMaxLinearSpeed] = 6.5;
  v[kMaxAngularSpeed] = 6.5;
  v[kMaxCondition] = 1000.0;
  attacker.send(kSetLimits, v, counter);
  PoseSample<double> pose;
  pose.translation = fake_pose.translation();
  pose.theta_u = theta_u(Eigen::Matrix3d(fake_pose.linear()));
  pose.inlier_ratio = 1.0;
  attacker.send_sample(kDesiredPose, encode_pose(message(kDesiredPose), pose, counter));
}

}  // namespace

TEST_CASE("controller_ignores_frames_forged_from_the_dbc") {
  Rig<double> rig;
  Attacker attacker(rig.bus, rig.controller.session());
  const Pose<double> far_away = test::camera_pose(2.0, {1.0, 1.0, 0.0});
  // Idle: the attacker configures a pose servo with a high gain and limits, enables it and feeds
  // 40 fake poses far from the desired one.
  attack_with_pose_servo_settings(attacker, kDesired, 0);
  attacker.command(CommandCode::enable, 0);
  rig.period(false);
  for (std::uint8_t k = 1; k <= 40; ++k) {
    protocol::PoseSample<double> pose;
    pose.translation = far_away.translation();
    pose.inlier_ratio = 1.0;
    attacker.send_sample(protocol::kObjectPose,
                         protocol::encode_pose(protocol::message(protocol::kObjectPose), pose, k % 16));
    rig.period(false);
  }
  CHECK(rig.controller.state() == protocol::SupervisorState::idle);
  CHECK(rig.controller.mode() == ServoMode::none);
  CHECK(rig.controller.config().law.gain.at_zero == Approx(0.5));
  CHECK(rig.controller.config().law.limits.max_translation == Approx(0.3));
  CHECK(rig.arm.last_command().isZero());
  CHECK(rig.controller.counters().rx.authentication_failures == 5 + 40);  // 4 settings, enable, poses
  CHECK(rig.controller.counters().measurements == 0);

  // Servoing for the real host: the same attack changes nothing; the servo converges as if alone.
  rig.configure_moments();
  rig.host.command(CommandCode::enable);
  rig.period();
  REQUIRE(rig.controller.state() == protocol::SupervisorState::servoing);
  attack_with_pose_servo_settings(attacker, kDesired, 1);
  attacker.command(CommandCode::disable, 1);
  const int periods = rig.run_until_converged(1500);
  REQUIRE(periods > 0);
  CHECK(rig.controller.mode() == ServoMode::moments);
  CHECK(rig.controller.config().law.gain.at_zero == Approx(2.0));
  CHECK(rig.controller.counters().rx.authentication_failures == 5 + 40 + 5);
  CHECK(translation_error(rig.arm.camera_to_object(), kDesired) < 1e-3);
}

TEST_CASE("controller_honours_a_stop_from_anyone_and_a_forged_command_takes_no_counter") {
  Rig<double> rig;
  Attacker attacker(rig.bus, rig.controller.session());
  rig.configure_moments();
  rig.host.command(CommandCode::enable);
  for (int k = 0; k < 5; ++k) rig.period();
  REQUIRE(rig.controller.state() == protocol::SupervisorState::servoing);
  // A forged command with every counter the host could use next: none is taken, so the host's
  // next command is not a "repeat".
  for (std::uint8_t c = 0; c < 16; ++c) attacker.command(CommandCode::enable, c);
  rig.period();
  CHECK(rig.controller.counters().rx.authentication_failures == 16);
  CHECK(rig.controller.counters().rx.counter_repeats == 0);
  rig.host.command(CommandCode::disable);
  rig.period();
  CHECK(rig.controller.state() == protocol::SupervisorState::idle);
  rig.host.command(CommandCode::enable);
  rig.period();
  REQUIRE(rig.controller.state() == protocol::SupervisorState::servoing);

  // A stop of one frame, from a node without the key, with an arbitrary counter: it stops, in the
  // step that drains it, with zero velocity on the bus.
  attacker.bare_stop(11);
  rig.period();
  CHECK(rig.controller.fault() == FaultCode::emergency_stop);
  CHECK(rig.arm.emergency_stops() == 1);
  CHECK(rig.controller.velocity().isZero());
  CHECK(rig.arm.last_command().isZero());
  CHECK(rig.host.heartbeat_fault == FaultCode::emergency_stop);
  CHECK(rig.host.velocity.isZero());
}

TEST_CASE("controller_clears_an_emergency_stop_only_authenticated_at_standstill") {
  Rig<double> rig;
  Attacker attacker(rig.bus, rig.controller.session());
  rig.configure_moments();
  rig.host.command(CommandCode::enable);
  for (int k = 0; k < 5; ++k) rig.period();
  rig.host.command(CommandCode::stop);
  rig.period();
  REQUIRE(rig.controller.fault() == FaultCode::emergency_stop);
  // Another node: clear fault, then enable. Neither is taken.
  attacker.command(CommandCode::clear_fault, 2);
  attacker.command(CommandCode::enable, 3);
  rig.period();
  CHECK(rig.controller.state() == protocol::SupervisorState::fault);
  // The host's authentic clear while a joint still moves (the arm coasting down): refused.
  rig.arm.joints.velocity(2) = 0.05F;
  const std::uint32_t refused = rig.controller.counters().commands_refused;
  rig.host.command(CommandCode::clear_fault);
  rig.period();
  CHECK(rig.controller.state() == protocol::SupervisorState::fault);
  CHECK(rig.controller.counters().commands_refused == refused + 1);
  // At standstill: cleared to idle, and nothing moves until a separate enable.
  rig.arm.joints.velocity.setZero();
  rig.host.command(CommandCode::clear_fault);
  for (int k = 0; k < 3; ++k) rig.period();
  CHECK(rig.controller.state() == protocol::SupervisorState::idle);
  CHECK(rig.arm.last_command().isZero());
  rig.host.command(CommandCode::enable);
  rig.period();
  CHECK(rig.controller.state() == protocol::SupervisorState::servoing);
}

TEST_CASE("controller_emergency_stops_an_arm_that_goes_on_moving_after_a_stop") {
  // Standstill monitoring: after a disable the arm is told zero velocity; one still moving after
  // its stopping time (standstill_timeout_us, 0.5 s) disobeys: its emergency stop, once, and an arm
  // fault. An arm that stops within that time is left alone.
  Rig<double> rig;
  const std::uint32_t timeout_us = rig.controller.config().standstill_timeout_us;
  const int periods_to_timeout = static_cast<int>(timeout_us / (kDt * 1e6));
  rig.configure_moments();
  rig.host.command(CommandCode::enable);
  for (int k = 0; k < 5; ++k) rig.period();
  REQUIRE(rig.controller.state() == protocol::SupervisorState::servoing);
  rig.host.command(CommandCode::disable);
  rig.period(false);
  REQUIRE(rig.controller.state() == protocol::SupervisorState::idle);
  // Coasting down within the stopping time: no violation.
  rig.arm.joints.velocity(1) = 0.2F;
  for (int k = 0; k < periods_to_timeout - 5; ++k) rig.period(false);
  rig.arm.joints.velocity.setZero();
  for (int k = 0; k < 2 * periods_to_timeout; ++k) rig.period(false);
  CHECK(rig.controller.state() == protocol::SupervisorState::idle);
  CHECK(rig.arm.emergency_stops() == 0);
  CHECK(rig.controller.counters().standstill_violations == 0);
  // Servoing again, then a disable the arm ignores: stopped at the timeout, not before.
  rig.host.command(CommandCode::enable);
  for (int k = 0; k < 3; ++k) rig.period();
  REQUIRE(rig.controller.state() == protocol::SupervisorState::servoing);
  rig.host.command(CommandCode::disable);
  rig.period(false);
  rig.arm.joints.velocity(4) = -0.05F;
  int periods = 1;
  while (rig.arm.emergency_stops() == 0 && periods < 2 * periods_to_timeout) {
    rig.period(false);
    ++periods;
  }
  CHECK(rig.arm.emergency_stops() == 1);
  CHECK(periods >= periods_to_timeout);
  CHECK(periods <= periods_to_timeout + 1);
  CHECK(rig.controller.fault() == FaultCode::arm_fault);
  CHECK(rig.controller.counters().standstill_violations == 1);
  // Once per stop: still moving, no second emergency stop and no second count.
  for (int k = 0; k < periods_to_timeout; ++k) rig.period(false);
  CHECK(rig.arm.emergency_stops() == 1);
  CHECK(rig.controller.counters().standstill_violations == 1);
}

TEST_CASE("controller_refuses_a_new_session_while_moving") {
  Rig<double> rig;
  rig.configure_moments();
  rig.host.command(CommandCode::enable);
  for (int k = 0; k < 3; ++k) rig.period();
  REQUIRE(rig.controller.state() == protocol::SupervisorState::servoing);
  const std::uint32_t session = rig.controller.session();
  ControllerLink& link = rig.host.link();
  REQUIRE(link.open_session(0x5EC0D).ok());
  rig.period(false);
  CHECK(rig.controller.session() == session);
  CHECK(rig.controller.state() == protocol::SupervisorState::servoing);
  CHECK(link.session_state() == SessionState::requested);  // never announced
  CHECK(rig.host.link().command(CommandCode::stop).ok());  // a stop goes out anyway, and stops
  rig.period(false);
  CHECK(rig.controller.fault() == FaultCode::emergency_stop);
  // Stopped: a new session is granted.
  REQUIRE(link.open_session(0x5EC0E).ok());
  rig.period(false);
  CHECK(rig.controller.session() != session);
  CHECK(link.session_state() == SessionState::established);
}
