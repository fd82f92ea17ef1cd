// The arm node (sim/arm_node): an arm on the bus that moves by the controller's authenticated
// CameraVelocity only, joins without changing the session, refuses what is forged, replayed or
// older than its join, stops by its own watchdog and never restarts in motion.
#include "vservo/arm_node/arm_node.hpp"

#include <catch2/catch.hpp>

#include "test_key.hpp"
#include "vservo/app/controller.hpp"
#include "vservo/hal/arm_parameters.hpp"
#include "vservo/hal/bus_only_arm.hpp"
#include "vservo/hal/loopback_bus.hpp"
#include "vservo/hal/seeded_random_source.hpp"
#include "vservo/hal/simulated_clock.hpp"
#include "vservo/protocol/message_frames.hpp"
#include "vservo/protocol/sample_assembler.hpp"

using namespace vservo;
using protocol::SignalValues;

namespace {

constexpr std::uint64_t kStepUs = 2000;  // the node's own step, as vs-arm's default

// The controller's side of the arm's protocol, scripted: it answers join requests with its
// session and next CameraVelocity freshness, and sends the camera velocities a test asks for,
// authenticated with `key` (the installation's, or an attacker's).
class ScriptedController {
 public:
  ScriptedController(hal::LoopbackBus& bus, std::uint32_t session, const protocol::AesKey& key = test::kTestKey)
      : node_(bus), channel_(key), join_rx_(protocol::message(protocol::kArmJoinRequest), 15, &channel_) {
    channel_.set_session(session);
  }

  // Answers the join requests that arrived; returns how many.
  int answer_joins() {
    int answered = 0;
    hal::ReceivedFrame r;
    while (node_.receive(r)) {
      if (r.frame.id != protocol::id_of(protocol::kArmJoinRequest)) continue;
      if (join_rx_.accept(r.frame, counters_) != protocol::SampleEvent::complete) continue;
      const SignalValues<double>& q = join_rx_.values();
      SignalValues<double> v{};
      v[protocol::kJoinSessionLow] = channel_.session() & 0xFFFFU;
      v[protocol::kJoinSessionHigh] = channel_.session() >> 16U;
      v[protocol::kJoinVelocityFreshnessLow] = velocity_freshness_ & 0xFFFFU;
      v[protocol::kJoinVelocityFreshnessHigh] = velocity_freshness_ >> 16U;
      v[protocol::kJoinEchoedNonceLow] = q[protocol::kJoinRequestNonceLow];
      v[protocol::kJoinEchoedNonceHigh] = q[protocol::kJoinRequestNonceHigh];
      send(protocol::kArmJoinAnnounce, v, join_counter_, handshake_freshness_);
      ++answered;
    }
    return answered;
  }

  // An authentic CameraVelocity sample (the frames also returned, for a replay).
  protocol::EncodedSample velocity(const hal::CameraTwist& twist) {
    SignalValues<double> v{};
    for (int k = 0; k < 6; ++k) v[static_cast<std::size_t>(protocol::kVx + k)] = static_cast<double>(twist(k));
    return send(protocol::kCameraVelocity, v, velocity_counter_, velocity_freshness_);
  }
  void replay(const protocol::EncodedSample& sample) {
    for (int k = 0; k < sample.frame_count; ++k) node_.send(sample.frames[static_cast<std::size_t>(k)]);
  }
  void session_announce(std::uint32_t session) {
    SignalValues<double> v{};
    v[protocol::kAnnounceSessionLow] = session & 0xFFFFU;
    v[protocol::kAnnounceSessionHigh] = session >> 16U;
    send(protocol::kSessionAnnounce, v, announce_counter_, handshake_freshness_);
  }
  void stop_from_anyone() {
    SignalValues<double> v{};
    v[protocol::kCommandCode] = static_cast<double>(protocol::CommandCode::stop);
    protocol::EncodedSample s = protocol::encode_sample(protocol::message(protocol::kControllerCommand), v, 9);
    node_.send(s.frames[0]);  // the first frame alone, unauthenticated
  }
  void set_session(std::uint32_t session) {
    channel_.set_session(session);
    velocity_freshness_ = 0;
  }

 private:
  protocol::EncodedSample send(protocol::MessageIndex index, const SignalValues<double>& v, std::uint8_t& counter,
                               std::uint32_t& freshness) {
    const protocol::MessageSpec& spec = protocol::message(index);
    protocol::EncodedSample s = protocol::encode_sample(spec, v, counter);
    REQUIRE(s.status == protocol::FrameStatus::ok);
    counter = protocol::next_counter(counter);
    protocol::authenticate(spec, s.frames.data(), channel_, freshness++);
    replay(s);
    return s;
  }

  hal::LoopbackNode node_;
  protocol::SecureChannel channel_;
  protocol::SampleAssembler<double> join_rx_;
  protocol::ReceiveCounters counters_{};
  std::uint32_t velocity_freshness_ = 0;
  std::uint32_t handshake_freshness_ = 0;
  std::uint8_t velocity_counter_ = 0;
  std::uint8_t join_counter_ = 0;
  std::uint8_t announce_counter_ = 0;
};

struct Rig {
  hal::SimulatedClock clock{1000000};
  hal::LoopbackBus bus{clock};
  hal::LoopbackNode arm_bus{bus};
  hal::SimulatedArm arm{hal::viper850_parameters(), hal::viper850_ready_configuration()};
  hal::SeededRandomSource random{11};
  ScriptedController controller{bus, 0x1234ABCDU};
  arm_node::ArmNode node;

  explicit Rig(const arm_node::ArmNodeConfig& config = keyed()) : node(arm_bus, arm, random, config) {}

  static arm_node::ArmNodeConfig keyed() {
    arm_node::ArmNodeConfig c;
    c.key = test::kTestKey;
    return c;
  }
  // The node's step and the controller's answers, for `us` microseconds.
  void run(std::uint64_t us) {
    for (std::uint64_t t = 0; t < us; t += kStepUs) {
      node.step(clock.now_us());
      controller.answer_joins();
      clock.advance(kStepUs);
    }
  }
  void join() {
    run(10 * kStepUs);
    REQUIRE(node.joined());
  }
  // `twist` every 20 ms for `us` microseconds, the node stepping in between.
  void command(const hal::CameraTwist& twist, std::uint64_t us) {
    for (std::uint64_t t = 0; t < us; t += 20000) {
      controller.velocity(twist);
      run(20000);
    }
  }
};

hal::CameraTwist forward(float speed) {
  hal::CameraTwist t = hal::CameraTwist::Zero();
  t(2) = speed;  // along the optical axis
  return t;
}

}  // namespace

TEST_CASE("arm_node_joins_with_the_session_and_moves_only_after_an_authentic_rest") {
  Rig rig;
  rig.join();
  CHECK(rig.node.session() == 0x1234ABCDU);
  CHECK(rig.node.counters().join_requests == 1);
  const hal::Vector6d start = rig.arm.joint_positions();
  // A motion before the controller was seen at rest is refused: the arm starts stopped.
  rig.command(forward(0.05F), 100000);
  CHECK_FALSE(rig.arm.enabled());
  CHECK(rig.node.counters().refused_while_stopped == 5);
  CHECK(rig.arm.joint_positions() == start);
  rig.command(hal::CameraTwist::Zero(), 20000);
  CHECK(rig.arm.enabled());
  // 0.05 m/s along the optical axis for 0.2 s: the camera advances 10 mm along its z axis (the
  // resolver realises camera twists exactly away from singularities: 1 µm is the integrator's
  // and the float command's error over the run).
  const Pose<double> before = rig.arm.base_M_camera();
  rig.command(forward(0.05F), 200000);
  const Pose<double> after = rig.arm.base_M_camera();
  const Eigen::Vector3d moved = before.rotation().transpose() * (after.translation() - before.translation());
  CHECK(moved.z() == Approx(0.010).margin(2e-4));
  CHECK(std::abs(moved.x()) < 2e-4);
  CHECK(std::abs(moved.y()) < 2e-4);
  CHECK(rig.node.counters().rx.authentication_failures == 0);
}

TEST_CASE("arm_node_refuses_velocities_forged_replayed_or_made_before_it_joined") {
  Rig rig;
  // Samples made before the node asked: authentic, in the session, but older than its join.
  const protocol::EncodedSample early = rig.controller.velocity(forward(0.05F));
  rig.join();
  rig.command(hal::CameraTwist::Zero(), 20000);
  REQUIRE(rig.arm.enabled());
  const std::uint32_t taken = rig.node.counters().commands;
  const hal::Vector6d start = rig.arm.joint_positions();

  rig.controller.replay(early);
  rig.run(20000);
  CHECK(rig.node.counters().commands == taken);
  CHECK(rig.node.counters().rx.authentication_failures == 1);

  // A node with the DBC but not the key, in the session announced in the clear.
  ScriptedController attacker(rig.bus, rig.node.session(), protocol::AesKey{0xBA, 0xD});
  for (int k = 0; k < 10; ++k) {
    attacker.velocity(forward(0.3F));
    rig.run(20000);
  }
  CHECK(rig.node.counters().commands == taken);
  CHECK(rig.node.counters().rx.authentication_failures == 11);

  // An authentic sample taken, then replayed.
  const protocol::EncodedSample zero = rig.controller.velocity(hal::CameraTwist::Zero());
  rig.run(20000);
  rig.controller.replay(zero);
  rig.run(20000);
  CHECK(rig.node.counters().commands == taken + 1);
  CHECK(rig.node.counters().rx.authentication_failures == 12);
  CHECK((rig.arm.joint_positions() - start).cwiseAbs().maxCoeff() == 0.0);
}

TEST_CASE("arm_node_stops_by_its_own_watchdog_when_the_controller_falls_silent") {
  Rig rig;
  rig.join();
  rig.command(hal::CameraTwist::Zero(), 20000);
  rig.command(forward(0.05F), 200000);
  REQUIRE(rig.arm.enabled());
  // The controller dies: no command from here. The arm stops command_timeout (0.25 s) after the
  // last one, to within one of its steps.
  const hal::Vector6d at_silence = rig.arm.joint_positions();
  rig.run(220000);  // 240 ms after the last command (sent at the start of the last period)
  CHECK(rig.arm.enabled());
  CHECK(rig.arm.command_watchdog_stops() == 0);
  rig.run(30000);
  CHECK_FALSE(rig.arm.enabled());
  CHECK(rig.arm.command_watchdog_stops() == 1);
  const hal::Vector6d stopped = rig.arm.joint_positions();
  CHECK((stopped - at_silence).norm() > 0.0);  // it went on for the timeout, as a drive would
  rig.run(1000000);
  CHECK(rig.arm.joint_positions() == stopped);
  // The controller comes back in motion: refused until it has been at rest.
  rig.command(forward(0.05F), 100000);
  CHECK(rig.arm.joint_positions() == stopped);
  CHECK(rig.node.counters().refused_while_stopped >= 5);
}

TEST_CASE("arm_node_honours_a_stop_from_anyone") {
  Rig rig;
  rig.join();
  rig.command(hal::CameraTwist::Zero(), 20000);
  rig.command(forward(0.05F), 100000);
  REQUIRE(rig.arm.enabled());
  ScriptedController other(rig.bus, 0, protocol::AesKey{0x01});
  other.stop_from_anyone();
  rig.run(kStepUs);
  CHECK_FALSE(rig.arm.enabled());
  CHECK(rig.node.counters().stops == 1);
  const hal::Vector6d stopped = rig.arm.joint_positions();
  rig.command(forward(0.05F), 100000);
  CHECK(rig.arm.joint_positions() == stopped);
}

TEST_CASE("arm_node_rejoins_when_another_session_is_announced_or_its_commands_stop") {
  Rig rig;
  rig.join();
  // The controller restarted: a new session, announced; its old stream fails, the node asks again.
  rig.controller.set_session(0x0BADCAFEU);
  rig.controller.session_announce(0x0BADCAFEU);
  rig.run(10 * kStepUs);
  CHECK(rig.node.joined());
  CHECK(rig.node.session() == 0x0BADCAFEU);
  CHECK(rig.node.counters().joins == 2);
  // Nothing authentic for longer than rejoin_after: it asks again (and is answered).
  rig.run(600000);
  CHECK(rig.node.counters().join_requests >= 3);
  CHECK(rig.node.joined());
}

TEST_CASE("arm_node_in_lockstep_moves_one_period_per_command_and_answers_each") {
  arm_node::ArmNodeConfig config = Rig::keyed();
  config.lockstep_period_s = 0.02;
  Rig rig(config);
  rig.join();
  hal::LoopbackNode host(rig.bus);
  rig.command(hal::CameraTwist::Zero(), 20000);
  const Pose<double> before = rig.arm.base_M_camera();
  rig.command(forward(0.05F), 200000);  // ten commands, however long the node waits in between
  rig.run(1000000);
  const Pose<double> after = rig.arm.base_M_camera();
  const Eigen::Vector3d moved = before.rotation().transpose() * (after.translation() - before.translation());
  CHECK(moved.z() == Approx(0.010).margin(2e-4));
  int answers = 0;
  hal::ReceivedFrame r;
  while (host.receive(r)) {
    if (r.frame.id == protocol::id_of(protocol::kArmJointPosition)) ++answers;
  }
  CHECK(answers == 11 * protocol::message(protocol::kArmJointPosition).frame_count);
  // A tracker that renders slowly leaves seconds between commands: the node stays joined and
  // answers the next one.
  rig.run(3000000);
  CHECK(rig.node.counters().join_requests == 1);
  rig.command(hal::CameraTwist::Zero(), 20000);
  CHECK(rig.node.counters().rx.authentication_failures == 0);
}

TEST_CASE("controller_answers_an_arm_join_and_publishes_no_joints_for_a_bus_only_arm") {
  hal::SimulatedClock clock{1000000};
  hal::LoopbackBus bus{clock};
  hal::LoopbackNode controller_bus{bus};
  hal::LoopbackNode arm_bus{bus};
  hal::LoopbackNode host{bus};
  hal::BusOnlyArm bus_only;
  hal::SeededRandomSource controller_random{3};
  hal::SeededRandomSource arm_random{4};
  app::Controller<double> controller(controller_bus, bus_only, clock, controller_random, test::with_test_key<double>());
  hal::SimulatedArm arm{hal::viper850_parameters(), hal::viper850_ready_configuration()};
  arm_node::ArmNode node(arm_bus, arm, arm_random, Rig::keyed());
  int controller_joints = 0;
  int arm_joints = 0;
  for (int k = 0; k < 50; ++k) {  // 1 s at 50 Hz, the node stepping ten times a period
    controller.step();
    for (int s = 0; s < 10; ++s) {
      node.step(clock.now_us());
      clock.advance(kStepUs);
    }
    hal::ReceivedFrame r;
    while (host.receive(r)) {
      controller_joints += r.frame.id == protocol::id_of(protocol::kJointPosition) ? 1 : 0;
      arm_joints += r.frame.id == protocol::id_of(protocol::kArmJointPosition) ? 1 : 0;
    }
  }
  CHECK(node.joined());
  CHECK(node.session() == controller.session());
  CHECK(node.counters().joins == 1);
  CHECK(node.counters().commands >= 48);  // every step's zero velocity after the join
  CHECK(node.counters().rx.authentication_failures == 0);
  CHECK(arm.enabled());  // at rest: the controller's zero velocity enabled it
  CHECK(controller_joints == 0);
  CHECK(arm_joints >= 49 * 3);  // every 20 ms
}
