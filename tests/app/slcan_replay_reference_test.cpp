// The recorded stream of the target replay test (tests/target/slcan_replay.py) and the host's
// answer to it: a closed-loop moment servo of the float controller (the image's scalar type) on
// the loopback bus, the host's and tracker's frames written as a candump log, and the velocity the
// host build of app::Controller<float> commanded after each period's frames. The checked-in copy
// in tests/data/replay/ must be what this build produces — the frames exactly, the velocities to
// 1e-6 m/s, rad/s (the same code and compiler; only inlining differences between Release and
// Debug may move the last float bits, ~1e-7 of values below 0.1). Set VSERVO_UPDATE_REPLAY_DATA=1
// to rewrite the copy after a deliberate change of the controller. The Cortex-M3 image computes in
// fixed point: the same stream replayed into the host build of app::Controller<FixedScalar> gives
// its velocities (moment_servo_fixed_velocities.txt), which integer arithmetic makes the image's
// exactly.
#include <catch2/catch.hpp>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "fake_arm.hpp"
#include "planar_scene.hpp"
#include "scripted_host.hpp"
#include "vservo/app/controller.hpp"
#include "vservo/app/controller_scalar.hpp"
#include "vservo/hal/bus_only_arm.hpp"
#include "vservo/hal/candump_log.hpp"
#include "vservo/hal/seeded_random_source.hpp"
#include "vservo/hal/simulated_clock.hpp"

using namespace vservo;

namespace {

// Records the host's and tracker's frames (not the controller's) as `candump -l` would.
struct HostFrameTap final : hal::FrameInjector {
  hal::CandumpWriter writer;
  const hal::Clock* clock = nullptr;
  bool on_frame(protocol::CanFrame& frame) override {
    const protocol::MessageSpec* spec = protocol::find_message(frame.id);
    if (spec != nullptr && spec->sender != protocol::Node::controller) {
      writer.write(hal::ReceivedFrame{frame, clock->now_us()});
    }
    return true;
  }
};

constexpr int kPeriods = 120;

// Runs the scenario; writes the log to `log_path` and returns the velocity lines
// "timestamp_us vx vy vz wx wy wz", one per period that received frames.
std::string run_scenario(const std::string& log_path) {
  const Pose<double> desired = test::camera_pose(0.5);
  const Pose<double> start = test::camera_pose(0.56, {0.12, -0.1, 0.35}, 0.03, -0.02);
  const auto object = test::complex_shape();
  hal::SimulatedClock clock{1000000};
  hal::LoopbackBus bus{clock};
  hal::LoopbackNode controller_node{bus};
  test::FakeArm arm(start);
  test::ScriptedHost host{bus};
  // The image's session source (controller_image.cpp), so that the image replaying these frames
  // draws the sessions their MACs were made in.
  hal::SeededRandomSource random(0x5EED);
  app::Controller<float> controller(controller_node, arm, clock, random, test::with_test_key<float>());
  HostFrameTap tap;
  tap.clock = &clock;
  REQUIRE(tap.writer.open(log_path, "can0"));
  bus.set_injector(&tap);
  host.open_session([&] { controller.step(); });

  std::ostringstream velocities;
  velocities.precision(9);
  auto period = [&](bool measure) {
    const std::uint64_t t = clock.now_us();
    if (measure) host.moments(test::image_polygon_moments(arm.camera_to_object(), object));
    controller.step();
    const Twist<float>& v = controller.velocity();
    velocities << t;
    for (int k = 0; k < 6; ++k) velocities << ' ' << v(k);
    velocities << '\n';
    arm.advance(1e-3 * protocol::kControlPeriodMs);
    clock.advance(1000u * protocol::kControlPeriodMs);
    host.receive();
  };
  host.select_mode(protocol::ServoMode::moments);
  // The longest watchdog the protocol allows (2.55 s): the replay feeds the image in lockstep
  // over a serial line, at whatever pace the machine running QEMU allows.
  host.set_target(0.5, 1e-4, 10, 255);
  host.set_gain(2.0);
  host.desired_moments(test::image_polygon_moments(desired, object));
  period(false);
  host.command(protocol::CommandCode::enable);
  for (int k = 0; k < kPeriods; ++k) period(true);
  bus.set_injector(nullptr);
  tap.writer.close();
  CHECK(controller.state() == protocol::SupervisorState::servoing);
  CHECK(controller.error_norm() < 0.05f);  // well on its way: the stream covers the transient
  return velocities.str();
}

// The recorded stream fed to a controller of scalar S as the image is fed it: each period's frames
// (one timestamp), then one step; the velocity lines as run_scenario writes them.
template <typename S>
std::string replay(const std::string& log_path) {
  const hal::CandumpLog log = hal::read_candump_log(log_path);
  REQUIRE(log.ok());
  hal::SimulatedClock clock{1000000};
  hal::LoopbackBus bus{clock};
  hal::LoopbackNode controller_node{bus};
  hal::LoopbackNode host_node{bus};
  hal::BusOnlyArm arm;
  hal::SeededRandomSource random(0x5EED);  // the image's sessions
  app::Controller<S> controller(controller_node, arm, clock, random, test::with_test_key<S>());
  std::ostringstream velocities;
  velocities.precision(9);
  for (std::size_t k = 0; k < log.frames.size();) {
    const std::uint64_t t = log.frames[k].timestamp_us;
    if (clock.now_us() < t) clock.advance(t - clock.now_us());
    for (; k < log.frames.size() && log.frames[k].timestamp_us == t; ++k) host_node.send(log.frames[k].frame);
    controller.step();
    velocities << t;
    for (int j = 0; j < 6; ++j) velocities << ' ' << static_cast<double>(controller.velocity()(j));
    velocities << '\n';
  }
  return velocities.str();
}

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

namespace {

// Compares two velocity files line by line (a timestamp, then six components): every line of
// `produced` has one in `stored` with the same timestamp and components within `margin`. Returns
// the number of lines compared.
int check_velocity_lines(std::istream& produced, std::istream& stored, double margin) {
  int lines = 0;
  for (std::string a, b; std::getline(produced, a);) {
    REQUIRE(std::getline(stored, b));
    std::istringstream pa(a), pb(b);
    std::uint64_t ta = 0, tb = 0;
    pa >> ta;
    pb >> tb;
    REQUIRE(ta == tb);
    for (int k = 0; k < 6; ++k) {
      double va = 0, vb = 0;
      pa >> va;
      pb >> vb;
      INFO("line " << lines + 1 << " component " << k);
      CHECK(va == Approx(vb).margin(margin));
    }
    ++lines;
  }
  return lines;
}

}  // namespace

TEST_CASE("replay_data_is_what_the_host_float_controller_produces") {
  const std::string data_dir = VSERVO_REPLAY_DATA_DIR;
  const std::string log_path = "slcan_replay_reference.log";
  const std::string velocities = run_scenario(log_path);
  const std::string log = read_file(log_path);
  std::remove(log_path.c_str());
  if (std::getenv("VSERVO_UPDATE_REPLAY_DATA") != nullptr) {
    std::ofstream(data_dir + "/moment_servo_float.log") << log;
    std::ofstream(data_dir + "/moment_servo_float_velocities.txt") << velocities;
  }
  // The candump log: exactly (every frame is integers and a timestamp).
  CHECK(log == read_file(data_dir + "/moment_servo_float.log"));
  // The velocities, line by line, to 1e-6.
  std::istringstream produced(velocities), stored(read_file(data_dir + "/moment_servo_float_velocities.txt"));
  const int lines = check_velocity_lines(produced, stored, 1e-6);
  std::string extra;
  CHECK_FALSE(std::getline(stored, extra));
  CHECK(lines == kPeriods + 1);
}

TEST_CASE("replay_velocities_are_what_the_host_fixed_point_controller_commands") {
  const std::string data_dir = VSERVO_REPLAY_DATA_DIR;
  const std::string velocities = replay<app::FixedScalar>(data_dir + "/moment_servo_float.log");
  if (std::getenv("VSERVO_UPDATE_REPLAY_DATA") != nullptr) {
    std::ofstream(data_dir + "/moment_servo_fixed_velocities.txt") << velocities;
  }
  // Integer arithmetic: the same velocities, to their printed digits.
  CHECK(velocities == read_file(data_dir + "/moment_servo_fixed_velocities.txt"));
  // And near the float controller's (the fixed-point pipeline's error, a few 10⁻⁴ of ‖v‖ here).
  std::istringstream fixed_lines(velocities), float_lines(read_file(data_dir + "/moment_servo_float_velocities.txt"));
  const int lines = check_velocity_lines(fixed_lines, float_lines, 2e-3);
  CHECK(lines == kPeriods + 1);
}
