// Instructions per controller step on the target: app::Controller<float> servoing on the moments
// of the complex planar object (the closed loop of tests/app/controller_test.cpp: a scripted
// host/tracker and a fake arm on the in-memory bus): the decoupled law once with L̂ at the desired
// pose and once with L̂ at the current pose, then the plane-pose law, whose first servo step (the
// estimator's global start) is reported apart from the warm-started steps that follow. Run under QEMU with -icount shift=0, where one instruction takes
// one nanosecond of virtual time and SysTick counts the virtual 25 MHz clock: one tick is 40
// instructions, so a step's instruction count is its SysTick ticks × 40 (±40). Printed, one line
// per model, as the figures of docs/benchmarks.md; the test asserts only that each run servoed
// (the timing itself is never asserted).
#include <catch2/catch.hpp>

#include "fake_arm.hpp"
#include "scripted_host.hpp"
#include "vservo/hal/seeded_random_source.hpp"
#include "vservo/app/controller.hpp"
#include "vservo/hal/simulated_clock.hpp"
#include "vservo/port/mps2_board.hpp"
#include "vservo/port/semihosting.hpp"
#include "vservo/port/systick_clock.hpp"

using namespace vservo;

namespace {

constexpr std::uint32_t kCoreHz = port::kCoreHz;                      // QEMU MPS2: SysTick's clock
constexpr std::uint64_t kInstructionsPerTick = 1000000000 / kCoreHz;  // -icount shift=0: 1 ns each
constexpr int kPeriods = 300;

struct StepFigures {
  std::uint64_t min = ~0ull, max = 0, total = 0;
  std::uint64_t first = 0;  // the first servo step (the enable step), not in min/max/mean
  int steps = 0;
};

enum class Law { decoupled_at_desired, decoupled_at_current, plane_pose };

StepFigures run(const port::SysTickClock& timer, Law law) {
  const Pose<double> desired = test::camera_pose(0.5);
  const auto object = test::complex_shape();
  hal::SimulatedClock clock{1000000};
  hal::LoopbackBus bus{clock};
  hal::LoopbackNode controller_node{bus};
  test::FakeArm arm(test::camera_pose(0.56, {0.12, -0.1, 0.35}, 0.03, -0.02));
  test::ScriptedHost host{bus};
  hal::SeededRandomSource random(1);
  app::Controller<float> controller(controller_node, arm, clock, random, test::with_test_key<float>());
  host.open_session([&] { controller.step(); });
  if (law == Law::plane_pose) {
    host.select_plane_pose_law();
  } else {
    host.select_mode(protocol::ServoMode::moments, 0, 0, law == Law::decoupled_at_desired ? 0 : 1);
  }
  host.set_target(0.5, 1e-4, 10, 3);
  host.set_gain(1.0);
  host.desired_moments(test::image_polygon_moments(desired, object));
  controller.step();
  host.command(protocol::CommandCode::enable);
  StepFigures f;
  for (int k = 0; k < kPeriods; ++k) {
    host.moments(test::image_polygon_moments(arm.camera_to_object(), object));
    const std::uint64_t start = timer.ticks();
    controller.step();
    const std::uint64_t ticks = timer.ticks() - start;
    // The enable step (the invariant choice, L̂* for every pair; the plane pose's global start)
    // is reported apart.
    if (k == 0) f.first = ticks;
    if (k > 0 && controller.state() == protocol::SupervisorState::servoing) {
      f.min = ticks < f.min ? ticks : f.min;
      f.max = ticks > f.max ? ticks : f.max;
      f.total += ticks;
      ++f.steps;
    }
    arm.advance(1e-3 * protocol::kControlPeriodMs);
    clock.advance(1000u * protocol::kControlPeriodMs);
    host.receive();
  }
  return f;
}

void report(const char* name, const StepFigures& f) {
  vservo_check::Message m;
  m << "step_instructions model=" << name << " steps=" << f.steps
    << " mean=" << static_cast<unsigned long long>(f.total * kInstructionsPerTick / static_cast<std::uint64_t>(f.steps))
    << " min=" << static_cast<unsigned long long>(f.min * kInstructionsPerTick)
    << " max=" << static_cast<unsigned long long>(f.max * kInstructionsPerTick)
    << " first=" << static_cast<unsigned long long>(f.first * kInstructionsPerTick) << "\n";
  port::semihost_write(m.text());
}

}  // namespace

TEST_CASE("controller_step_instructions_for_each_moment_law") {
  static port::SysTickClock timer(kCoreHz);
  const StepFigures at_desired = run(timer, Law::decoupled_at_desired);
  const StepFigures at_current = run(timer, Law::decoupled_at_current);
  const StepFigures plane_pose = run(timer, Law::plane_pose);
  REQUIRE(at_desired.steps > 10);
  REQUIRE(at_current.steps > 10);
  REQUIRE(plane_pose.steps > 10);
  report("desired", at_desired);
  report("current", at_current);
  report("plane_pose", plane_pose);
}
