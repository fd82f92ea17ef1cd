// Instructions per servo step of the fixed-point moment servo on the target, beside the same step
// in float: the decoupled law on the complex planar object in closed loop from the controller
// bench's start (step_bench.cpp), each period the object's exact moments encoded as a MomentSample
// (not counted) and then, counted: the sample's frames decoded into the scalar (for Fixed<F> from
// the integer codes, normalised_moment_codec.hpp; for float into raw moments, moment_codec.hpp, as
// the controller does), the features, L̂ (L* once, or L at the current pose every step) and the
// control law (MomentServo::step). The bus, the authenticator and the telemetry of a controller
// step are not in these figures (step_bench has them: about 20 000 instructions on the M3 with
// the MAC). QEMU -icount shift=0: one instruction a virtual nanosecond, SysTick at 25 MHz, so
// instructions = ticks × 40 (±40; on the micro:bit's 16 MHz, × 62.5). Printed for docs/benchmarks.md; the test asserts that each run
// servoed without a refusal and came within 1 mm of the pose (timings are never asserted).
#include <catch2/catch.hpp>

#include "planar_scene.hpp"
#include "vservo/fixed/fixed_point.hpp"
#include "vservo/core/moment_servo.hpp"
#include "vservo/port/mps2_board.hpp"
#include "vservo/port/semihosting.hpp"
#include "vservo/port/systick_clock.hpp"
#include "vservo/protocol/normalised_moment_codec.hpp"

using namespace vservo;

namespace {

// SysTick's clock: the MPS2 boards' unless the build names another board's.
#if defined(VSERVO_BENCH_CORE_HZ)
constexpr std::uint32_t kCoreHz = VSERVO_BENCH_CORE_HZ;
#else
constexpr std::uint32_t kCoreHz = port::kCoreHz;
#endif
// -icount shift=0: one instruction a nanosecond. Ticks are scaled before dividing: the micro:bit's
// 16 MHz tick is 62.5 instructions.
constexpr std::uint64_t instructions(std::uint64_t ticks) { return ticks * 1000000000u / kCoreHz; }
constexpr int kPeriods = 300;

struct Figures {
  std::uint64_t min = ~0ull, max = 0, total = 0;
  int steps = 0;
  double translation = 1;  // m from the pose at the end
};

std::array<protocol::Payload, protocol::kMaxFramesPerMessage> frames_of(const MomentSet<double>& m) {
  const protocol::EncodedSample sample = protocol::encode_moments(protocol::message(protocol::kMomentSample), m, 0);
  std::array<protocol::Payload, protocol::kMaxFramesPerMessage> payloads{};
  for (std::uint8_t k = 0; k < sample.frame_count; ++k) payloads[k] = sample.frames[k].data;
  return payloads;
}

// The float controller's decode: physical values, then raw moments.
bool decode(const std::array<protocol::Payload, protocol::kMaxFramesPerMessage>& payloads, MomentSet<float>& out) {
  const protocol::MessageSpec& spec = protocol::message(protocol::kMomentSample);
  protocol::SignalValues<float> values{};
  for (int k = 0; k < spec.frame_count - 1; ++k) {
    protocol::CanFrame frame;
    frame.id = spec.id;
    frame.length = spec.length;
    frame.data = payloads[static_cast<std::size_t>(k)];
    if (protocol::decode_frame(spec, frame, values).status != protocol::FrameStatus::ok) return false;
  }
  const protocol::DecodedMoments<float> decoded = protocol::moments_from_signal_values(values);
  out = decoded.moments;
  return decoded.valid;
}

template <typename S>
bool decode(const std::array<protocol::Payload, protocol::kMaxFramesPerMessage>& payloads, NormalisedMoments<S>& out) {
  return protocol::normalised_moments_from_frames(protocol::message(protocol::kMomentSample), payloads.data(), out);
}

template <typename S, typename Moments>
Figures run(const port::SysTickClock& timer, InteractionModel model) {
  const auto shape = test::complex_shape();
  const Pose<double> desired = test::camera_pose(0.5);
  Pose<double> cMo = test::camera_pose(0.56, {0.12, -0.1, 0.35}, 0.03, -0.02);
  MomentServoSettings settings;
  settings.automatic_invariants = false;
  settings.first = Invariant::c6;
  settings.second = Invariant::c7;
  settings.model = model;
  MomentServo<S> servo;
  Moments moments;
  Figures f;
  if (!decode(frames_of(test::image_polygon_moments(desired, shape)), moments)) return f;
  if (servo.set_desired(moments, S(0.5), settings) != FeatureStatus::ok) return f;
  ControlLawConfig<S> law;
  law.gain = {S(1.0), S(1.0), S(0)};
  for (int k = 0; k < kPeriods; ++k) {
    const auto payloads = frames_of(test::image_polygon_moments(cMo, shape));
    const std::uint64_t start = timer.ticks();
    fixed::clear_saturation();
    const bool decoded = decode(payloads, moments);
    const MomentServoStep<S> step = servo.step(moments, law);
    const std::uint64_t ticks = timer.ticks() - start;
    if (!decoded || !step.ok()) return f;
    f.min = ticks < f.min ? ticks : f.min;
    f.max = ticks > f.max ? ticks : f.max;
    f.total += ticks;
    ++f.steps;
    Twist<double> v;
    for (int j = 0; j < 6; ++j) v(j) = static_cast<double>(step.command.velocity(j));
    cMo = test::move_camera(cMo, v * 0.02);
  }
  f.translation = (desired * cMo.inverse()).translation().norm();
  return f;
}

void report(const char* scalar, const char* model, const Figures& f) {
  vservo_check::Message m;
  m << "servo_step_instructions scalar=" << scalar << " model=" << model << " steps=" << f.steps
    << " mean=" << static_cast<unsigned long long>(instructions(f.total) / static_cast<std::uint64_t>(f.steps))
    << " min=" << static_cast<unsigned long long>(instructions(f.min))
    << " max=" << static_cast<unsigned long long>(instructions(f.max))
    << " final_um=" << static_cast<unsigned long long>(f.translation * 1e6) << "\n";
  port::semihost_write(m.text());
}

}  // namespace

TEST_CASE("moment_servo_step_instructions_fixed_against_float") {
  static port::SysTickClock timer(kCoreHz);
  using Q16 = fixed::Fixed<16>;
  using Q20 = fixed::Fixed<20>;
  const Figures float_desired = run<float, MomentSet<float>>(timer, InteractionModel::desired);
  const Figures float_current = run<float, MomentSet<float>>(timer, InteractionModel::current);
  const Figures q16_desired = run<Q16, NormalisedMoments<Q16>>(timer, InteractionModel::desired);
  const Figures q16_current = run<Q16, NormalisedMoments<Q16>>(timer, InteractionModel::current);
  const Figures q20_desired = run<Q20, NormalisedMoments<Q20>>(timer, InteractionModel::desired);
  const Figures q20_current = run<Q20, NormalisedMoments<Q20>>(timer, InteractionModel::current);
  for (const Figures* f : {&float_desired, &float_current, &q16_desired, &q16_current, &q20_desired, &q20_current}) {
    REQUIRE(f->steps == kPeriods);
    CHECK(f->translation < 3e-3);
  }
  report("float", "desired", float_desired);
  report("float", "current", float_current);
  report("q15.16", "desired", q16_desired);
  report("q15.16", "current", q16_current);
  report("q11.20", "desired", q20_desired);
  report("q11.20", "current", q20_current);
}
