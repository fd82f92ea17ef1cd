// The pose servo's motion compensation (SelectMode.FeedForward; docs/math.md, "Motion
// compensation") in kinematic closed loops with no renderer: the controller application on the
// loopback bus, a scripted host that sends the exact (or noisy) pose of a moving object, and a
// camera that integrates the commanded twist exactly over one period. The measurement of period k
// is the pose after the velocity of period k−1 acted (the lockstep delay). The object moves at a
// constant 5 cm/s, or like a hand (smooth translation and rotation); with feed-forward the steady
// error is far below the plain law's ∂e/∂t / λ, and the loop stays stable from a large start and
// with pose noise. The estimate restarts on a missing measurement, a fault and a mode change.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <random>

#include "scripted_host.hpp"
#include "vservo/app/controller.hpp"
#include "vservo/core/pose_servo.hpp"
#include "vservo/hal/seeded_random_source.hpp"
#include "vservo/hal/simulated_clock.hpp"

using namespace vservo;
using protocol::CommandCode;
using protocol::ServoMode;

namespace {

constexpr double kDt = 0.01;   // the controller's default period
constexpr double kGain = 1.0;  // λ, 1/s: the host's default gain
constexpr double kDegree = M_PI / 180.0;

Pose<double> make_pose(const Eigen::Vector3d& t, const Eigen::Vector3d& tu) {
  Pose<double> p = Pose<double>::Identity();
  p.linear() = rotation_exp(tu);
  p.translation() = t;
  return p;
}

// The desired pose c*Mo: the object 0.5 m in front of the camera, facing it.
const Pose<double> kDesired = make_pose({0.0, 0.0, 0.5}, Eigen::Vector3d::Zero());

// bMo(t): where the object is in the base frame at time t.
using ObjectTrajectory = std::function<Pose<double>(double)>;

// 5 cm/s along the base x axis, not rotating (a conveyor).
Pose<double> conveyor(double t) { return make_pose({0.05 * t, 0.0, 0.0}, Eigen::Vector3d::Zero()); }

// A hand holding the object: sums of slow sines (0.1 … 0.17 Hz), 3 cm and 10° amplitudes — up to
// 3 cm/s and 10°/s, smooth (every derivative bounded), never periodic over the run.
Pose<double> hand(double t) {
  const double w = 2.0 * M_PI;
  const Eigen::Vector3d translation(0.03 * std::sin(w * 0.15 * t), 0.025 * std::sin(w * 0.11 * t + 0.7),
                                    0.015 * std::sin(w * 0.13 * t + 1.9));
  const Eigen::Vector3d rotation =
      kDegree * Eigen::Vector3d(10.0 * std::sin(w * 0.12 * t + 0.3), 8.0 * std::sin(w * 0.17 * t + 2.1),
                                10.0 * std::sin(w * 0.1 * t + 1.2));
  return make_pose(translation, rotation);
}

// The camera on a perfect arm: bMc ← bMc · exp(v Δt) for the twist commanded last, the object on
// its trajectory. A failure-free hal::Arm (the controller's fault paths are tested elsewhere).
class KinematicWorld final : public hal::Arm {
 public:
  KinematicWorld(ObjectTrajectory object, const Pose<double>& start_cMo)
      : object_(std::move(object)), bMc_(object_(0.0) * start_cMo.inverse()) {}

  void advance(double dt) {
    if (enabled_) bMc_ = bMc_ * twist_exp<double>(command_.cast<double>() * dt);
    t_ += dt;
  }

  Pose<double> camera_to_object() const { return bMc_.inverse() * object_(t_); }

 private:
  hal::ArmStatus do_enable() override {
    enabled_ = true;
    return hal::ArmStatus::ok;
  }
  void do_emergency_stop() override {
    command_.setZero();
    enabled_ = false;
  }
  bool do_enabled() const override { return enabled_; }
  hal::ArmStatus do_command_camera_velocity(const hal::CameraTwist& twist) override {
    command_ = twist;
    return hal::ArmStatus::ok;
  }
  hal::ArmStatus do_command_joint_velocity(const hal::JointVector&) override { return hal::ArmStatus::fault; }
  hal::ArmStatus do_read_joint_state(hal::JointState& out) const override {
    out = hal::JointState{};
    return hal::ArmStatus::ok;
  }

  ObjectTrajectory object_;
  Pose<double> bMc_;
  hal::CameraTwist command_ = hal::CameraTwist::Zero();
  bool enabled_ = false;
  double t_ = 0.0;
};

// ‖s − s*‖ of the 2½D features at the true pose.
double true_error_norm(const Pose<double>& cMo) {
  const PoseFeatures<double> f = pose_features<double>(cMo.translation(), theta_u(Eigen::Matrix3d(cMo.linear())),
                                                       kDesired.translation(), Eigen::Vector3d::Zero());
  REQUIRE(f.valid);
  return f.error.norm();
}

struct PoseNoise {
  double translation = 0.0;  // σ per axis, m
  double rotation = 0.0;     // σ per axis, rad
};

struct Loop {
  hal::SimulatedClock clock{1000000};
  hal::LoopbackBus bus{clock};
  hal::LoopbackNode controller_node{bus};
  KinematicWorld world;
  test::ScriptedHost host{bus};
  hal::SeededRandomSource sessions{7};
  app::Controller<double> controller;
  std::mt19937 random{7};

  Loop(ObjectTrajectory object, const Pose<double>& start, bool feed_forward)
      : world(std::move(object), start),
        controller(controller_node, world, clock, sessions, test::with_test_key<double>()) {
    host.open_session([this] { controller.step(); });
    host.select_mode(ServoMode::pose, 0, 0, 2, feed_forward);
    host.set_target(0.5, 1e-4, 10, 3);
    host.set_gain(kGain);
    host.set_limits(0.3, 1.6, 1000.0);
    host.pose(protocol::kDesiredPose, kDesired);
    period(false);
    host.command(CommandCode::enable);
  }

  // One period: the tracker measures (optionally noisy), the controller steps, the camera and the
  // object move.
  void period(bool measure = true, const PoseNoise& noise = {}) {
    if (measure) {
      Pose<double> measured = world.camera_to_object();
      if (noise.translation > 0.0 || noise.rotation > 0.0) {
        std::normal_distribution<double> t(0.0, noise.translation);
        std::normal_distribution<double> r(0.0, noise.rotation);
        measured.translation() += Eigen::Vector3d(t(random), t(random), t(random));
        measured.linear() = measured.linear() * rotation_exp(Eigen::Vector3d(r(random), r(random), r(random)));
      }
      host.pose(protocol::kObjectPose, measured);
    }
    controller.step();
    world.advance(kDt);
    clock.advance(static_cast<std::uint64_t>(kDt * 1e6));
    host.receive();
  }
};

struct Run {
  double peak_error = 0.0;    // max ‖e‖ over the whole run
  double steady_error = 0.0;  // max ‖e‖ over the last `steady_seconds`
  double error_at_5s = 0.0;
  bool faulted = false;
};

Run run(ObjectTrajectory object, const Pose<double>& start, bool feed_forward, double seconds, double steady_seconds,
        const PoseNoise& noise = {}) {
  Loop loop(std::move(object), start, feed_forward);
  Run r;
  const int periods = static_cast<int>(std::lround(seconds / kDt));
  const int steady_from = periods - static_cast<int>(std::lround(steady_seconds / kDt));
  for (int k = 0; k < periods; ++k) {
    loop.period(true, noise);
    if (loop.controller.state() == protocol::SupervisorState::fault) {
      r.faulted = true;
      return r;
    }
    const double e = true_error_norm(loop.world.camera_to_object());
    r.peak_error = std::max(r.peak_error, e);
    if (k >= steady_from) r.steady_error = std::max(r.steady_error, e);
    if (k == static_cast<int>(std::lround(5.0 / kDt))) r.error_at_5s = e;
  }
  return r;
}

}  // namespace

TEST_CASE("feed_forward_removes_the_steady_error_of_a_conveyor_at_5_cm_per_s") {
  // The plain law lags by ∂e/∂t / λ: 0.05 m/s at Z = 0.5 m is ẋ = 0.1/s, so ‖e‖ → 0.1 (5 cm).
  const Run plain = run(conveyor, kDesired, false, 15.0, 5.0);
  const Run compensated = run(conveyor, kDesired, true, 15.0, 5.0);
  std::cout << "conveyor 5 cm/s, steady max |e|: plain " << plain.steady_error << ", feed-forward "
            << compensated.steady_error << " (ratio " << plain.steady_error / compensated.steady_error << ")\n";
  REQUIRE_FALSE(plain.faulted);
  REQUIRE_FALSE(compensated.faulted);
  CHECK(plain.steady_error == Approx(0.1).epsilon(0.02));
  CHECK(compensated.steady_error * 5.0 <= plain.steady_error);
}

TEST_CASE("feed_forward_reduces_the_steady_error_of_a_hand_like_motion_fivefold") {
  // The estimate follows a changing ∂e/∂t τ + Δt/2 = 0.105 s late: for motions of 0.1 … 0.17 Hz the
  // remaining error is about ω (τ + Δt/2) ≈ 0.07 … 0.11 of the plain law's.
  const Run plain = run(hand, kDesired, false, 30.0, 20.0);
  const Run compensated = run(hand, kDesired, true, 30.0, 20.0);
  std::cout << "hand-like motion, steady max |e|: plain " << plain.steady_error << ", feed-forward "
            << compensated.steady_error << " (ratio " << plain.steady_error / compensated.steady_error << ")\n";
  REQUIRE_FALSE(plain.faulted);
  REQUIRE_FALSE(compensated.faulted);
  CHECK(compensated.steady_error * 5.0 <= plain.steady_error);
}

TEST_CASE("feed_forward_converges_from_a_large_start_with_pose_noise") {
  // 15 cm and 40° from the desired pose while the object moves, the pose measured with the
  // tracker-like noise σ = 0.2 mm and 0.05° per axis.
  const Pose<double> start = make_pose({0.09, -0.06, 0.6}, 40.0 * kDegree * Eigen::Vector3d(2.0, 2.0, 1.0) / 3.0);
  REQUIRE((start.translation() - kDesired.translation()).norm() == Approx(0.147).epsilon(0.01));
  const PoseNoise noise{0.2e-3, 0.05 * kDegree};
  const double start_error = true_error_norm(start);
  // The hand's steady error without noise and without feed-forward, for the fivefold reduction.
  const double plain_hand = run(hand, kDesired, false, 20.0, 10.0).steady_error;
  for (const bool conveying : {true, false}) {
    const Run r = run(conveying ? ObjectTrajectory(conveyor) : ObjectTrajectory(hand), start, true, 20.0, 10.0, noise);
    std::cout << (conveying ? "conveyor" : "hand") << ", large start with noise: |e| start " << start_error << ", peak "
              << r.peak_error << ", at 5 s " << r.error_at_5s << ", steady max " << r.steady_error << "\n";
    REQUIRE_FALSE(r.faulted);
    // Bounded: the 2½D error decreases from the start on; the object's motion before the estimate
    // settles (τ = 0.1 s at 5 cm/s: ∆x = 0.01) may add a little.
    CHECK(r.peak_error <= start_error + 0.01);
    // Converging: 5 s are 5 time constants 1/λ (e^−5 = 0.7 %), and the saturated start costs
    // less than a second at 0.3 m/s and 1.6 rad/s.
    CHECK(r.error_at_5s <= 0.02 * start_error);
    if (conveying) {
      // Steady: the noise left in the loop. The features see σ/Z = 4e-4 in x and y and 8.7e-4 rad
      // in θu per axis, ‖noise‖ ≈ 1.7e-3 per sample. The camera follows it through two low-pass
      // filters (the estimator's, whose differences telescope, and the loop's λΔt = 0.01 per step),
      // so its true error stays below one sample's noise norm.
      CHECK(r.steady_error <= 1.7e-3);
    } else {
      // The hand: the estimator's lag dominates; the noise does not spoil the fivefold reduction.
      CHECK(r.steady_error * 5.0 <= plain_hand);
    }
  }
}

TEST_CASE("select_mode_feed_forward_bit_changes_the_velocity_commanded_for_a_moving_object") {
  Loop plain(conveyor, kDesired, false);
  Loop compensated(conveyor, kDesired, true);
  for (int k = 0; k < 100; ++k) {
    plain.period();
    compensated.period();
  }
  // The object moves at 5 cm/s along base x (= camera x at the desired pose): after 1 s the
  // compensated camera follows it at nearly its speed, the plain one only at λ times its lag.
  const Twist<double> object_twist = (Twist<double>() << 0.05, 0.0, 0.0, 0.0, 0.0, 0.0).finished();
  INFO("plain " << plain.host.velocity.transpose() << ", compensated " << compensated.host.velocity.transpose());
  CHECK((compensated.host.velocity - object_twist).norm() < 0.2 * (plain.host.velocity - object_twist).norm());
  CHECK(compensated.controller.error_rate().norm() > 0.09);  // ẋ = 0.1/s, estimated
  CHECK(plain.controller.error_rate().isZero());
}

TEST_CASE("feed_forward_estimate_restarts_on_a_missing_measurement_a_fault_and_a_mode_change") {
  Loop loop(conveyor, kDesired, true);
  for (int k = 0; k < 50; ++k) loop.period();
  REQUIRE(loop.controller.error_rate().norm() > 0.05);
  CHECK(loop.controller.counters().error_rate_restarts == 0);

  // One image lost: the next difference would span two periods.
  loop.period(false);
  loop.period();
  CHECK(loop.controller.counters().error_rate_restarts == 1);
  CHECK(loop.controller.error_rate().isZero());  // restarted: this measurement is the first
  for (int k = 0; k < 50; ++k) loop.period();
  REQUIRE(loop.controller.error_rate().norm() > 0.05);

  // Tracking lost: a fault, zero velocity, the estimate forgotten.
  loop.host.tracking(protocol::TrackingState::lost);
  loop.period();
  REQUIRE(loop.controller.state() == protocol::SupervisorState::fault);
  CHECK(loop.controller.error_rate().isZero());

  // Cleared and re-selected without feed-forward: nothing estimated any more.
  loop.host.command(CommandCode::clear_fault);
  loop.period(false);
  REQUIRE(loop.controller.state() == protocol::SupervisorState::idle);
  loop.host.select_mode(ServoMode::pose, 0, 0, 2, false);
  loop.host.command(CommandCode::enable);
  loop.period(false);
  for (int k = 0; k < 20; ++k) loop.period();
  REQUIRE(loop.controller.state() != protocol::SupervisorState::fault);
  CHECK(loop.controller.error_rate().isZero());
}
