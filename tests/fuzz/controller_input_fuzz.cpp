// libFuzzer target of the controller's whole input path: app::Controller<double> on a loopback bus,
// its arm scripted by the input, fed a fuzzed sequence of frames interleaved with step() calls.
// Frames are raw (any identifier, length and bytes: the CRC stops nearly all of them) or built by
// the host's encoder (host_frames.hpp) from fuzzed values, from the moments of a fuzzed polygon or
// from a fuzzed pose, so that the fuzzer reaches the settings, the supervisor and the servo laws.
// Those are authenticated with the controller's key in the session the host's link opens (the
// input may ask for new sessions), with the next freshness value or a repeated or skipped one, and
// sometimes forged (a wrong MAC).
// Asserted after every step (abort otherwise):
//  - the commanded twist is finite and inside the velocity limits in force (they cannot change while
//    the arm may move);
//  - it is zero in the idle and fault states, and so is what the arm was last told then;
//  - the arm is told exactly the commanded twist while the supervisor allows motion;
//  - the controller's counters only grow;
//  - no forged sample is taken: in an input without raw frames, the samples counted are at most
//    those sent with the key.
// ASan and UBSan report the rest. Built with clang by scripts/fuzz.sh (CTest controller_input_fuzz).
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <memory>

#include "byte_reader.hpp"
#include "check.hpp"
#include "host_frames.hpp"
#include "scripted_arm.hpp"
#include "vservo/app/controller.hpp"
#include "vservo/common/polygon_moments.hpp"
#include "vservo/hal/loopback_bus.hpp"
#include "vservo/hal/seeded_random_source.hpp"
#include "vservo/hal/simulated_clock.hpp"
#include "vservo/host/controller_link.hpp"
#include "vservo/protocol/moment_codec.hpp"
#include "vservo/protocol/pose_codec.hpp"

namespace {

using namespace vservo;
using fuzz::ByteReader;

using vservo::fuzz::check;

// The messages the controller receives (its acceptance filters let only these through).
constexpr protocol::MessageIndex kInputs[] = {
    protocol::kControllerCommand, protocol::kSelectMode,     protocol::kSetGain,        protocol::kSetLimits,
    protocol::kSetTarget,         protocol::kDesiredMoments, protocol::kDesiredPose,    protocol::kMomentSample,
    protocol::kObjectPose,        protocol::kTrackingStatus, protocol::kSessionRequest,  protocol::kArmJoinRequest,
};
constexpr unsigned kInputCount = sizeof(kInputs) / sizeof(kInputs[0]);

// Bounded work per input. Under the sanitizers the plane-pose moment law's global start (some
// hundred Levenberg-Marquardt solves: 35 ms without them) takes about 2 s, at every enable in that
// law and at each servo step whose tracking refinement fails; the other laws' steps take a
// millisecond or two. An input of a hundred such steps would take minutes and be reported as a
// timeout, and adds nothing the first few did not reach: an input is processed until it has made
// kMaxPlanePoseWork enables or servo steps in that law, kMaxEnables enables or kMaxSteps steps.
constexpr unsigned kMaxPlanePoseWork = 4;
constexpr unsigned kMaxEnables = 4;
constexpr unsigned kMaxSteps = 256;

// The key of the fuzzed installation (any non-zero key: the harness is both ends).
constexpr protocol::AesKey kKey = {0x5f, 0x3a, 0x9c, 0x0e, 0x71, 0xb2, 0xd4, 0x8f,
                                   0xa6, 0xe0, 0x1c, 0x93, 0x2d, 0x7b, 0x58, 0xe4};

// A value inside the signal's range from a fuzzed raw code (the range's maximum when the code is
// outside it), so that most fuzzed samples are encodable.
double value_from_code(const protocol::SignalSpec& signal, std::uint64_t code) {
  const protocol::PhysicalSignal<double> decoded = protocol::decode_signal<double>(signal, code);
  return decoded.status == protocol::SignalStatus::ok ? decoded.value : signal.maximum;
}

std::array<std::uint32_t, 18> counter_fields(const app::ControllerCounters& c) {
  const protocol::ReceiveCounters& r = c.rx;
  return {r.frames_ok,           r.samples_ok,         r.crc_errors,       r.wrong_length,
          r.bad_frame_index,     r.out_of_range,       r.counter_repeats,  r.counter_jumps,
          r.samples_lost,        r.partial_samples,    r.unknown_id,       c.steps,
          c.measurements,        c.stale_measurements, c.commands_refused, c.send_failures,
          c.error_rate_restarts, c.error_rate_clamps};
}

hal::ArmStatus arm_status(unsigned code) {
  // Mostly ok: a refusing arm faults the controller at once, and the servo is worth reaching.
  constexpr hal::ArmStatus kStatuses[] = {
      hal::ArmStatus::ok,    hal::ArmStatus::ok,       hal::ArmStatus::ok,    hal::ArmStatus::not_enabled,
      hal::ArmStatus::limit, hal::ArmStatus::singular, hal::ArmStatus::fault, hal::ArmStatus::invalid_command};
  return kStatuses[code % (sizeof(kStatuses) / sizeof(kStatuses[0]))];
}

class Harness {
 public:
  explicit Harness(ByteReader& in)
      : in_(in),
        bus_(clock_),
        controller_node_(bus_),
        host_node_(bus_),
        link_(host_node_, kKey),
        random_(in.u64()),
        controller_(
            std::make_unique<app::Controller<double>>(controller_node_, arm_, clock_, random_, config_from(in))),
        frames_(kKey) {
    open_session();
  }

  void run() {
    while (!in_.empty() && plane_pose_work_ < kMaxPlanePoseWork && enables_ < kMaxEnables && steps_ < kMaxSteps) {
      switch (in_.choice(10)) {
        case 0:
        case 1: step(); break;
        case 2: send_raw(); break;
        case 3: send_fuzzed_sample(); break;
        case 4: send_command(); break;
        case 5: send_polygon_moments(); break;
        case 6: send_pose(); break;
        case 7: script_arm(); break;
        case 8: open_session(); break;
        default: script_bus(); break;
      }
    }
    step();
  }

 private:
  static app::ControllerConfig<double> config_from(ByteReader& in) {
    app::ControllerConfig<double> config;
    config.max_counter_delta = static_cast<std::uint8_t>(1U + in.choice(protocol::kCounterModulus - 1U));
    config.watchdog_periods = static_cast<std::uint8_t>(1U + in.choice(8));
    config.max_frames_per_step = static_cast<std::uint16_t>(in.flag() ? 1U + in.choice(64) : 64U);
    config.install_filters = !in.flag();
    config.key = kKey;
    return config;
  }

  void step() {
    // Usually one period; sometimes late, early or a long silence (the watchdog's cases).
    const std::uint64_t period = controller_->config().period_us;
    const unsigned timing = in_.choice(8);
    clock_.advance(timing < 5 ? period : timing == 5 ? period / 2 : timing == 6 ? 3 * period / 2 : 10 * period);
    const auto before = counter_fields(controller_->counters());
    const unsigned commands_before = arm_.commands();
    const SupervisorState state_before = controller_->state();
    controller_->step();
    ++steps_;
    const bool enabled = state_before != SupervisorState::servoing && controller_->state() == SupervisorState::servoing;
    const bool served = (state_before == SupervisorState::servoing || state_before == SupervisorState::converged) &&
                        controller_->counters().measurements != before[12];
    if (enabled) ++enables_;
    if ((enabled || served) && controller_->mode() == protocol::ServoMode::moments &&
        controller_->moment_servo().law() == MomentLaw::plane_pose) {
      ++plane_pose_work_;
    }
    link_.poll();  // drains the telemetry, as a host does
    if (link_.session_state() == SessionState::established && link_.session() != session_) {
      session_ = link_.session();
      frames_.start_session(session_);
    }

    const auto after = counter_fields(controller_->counters());
    for (std::size_t k = 0; k < after.size(); ++k) check(after[k] >= before[k]);
    check(controller_->counters().steps == before[11] + 1);
    if (!raw_frames_sent_) check(controller_->counters().rx.samples_ok <= authentic_samples_sent_);

    const Twist<double>& v = controller_->velocity();
    check(v.allFinite());
    check(within(v, controller_->config().law.limits));

    const SupervisorState state = controller_->state();
    const bool moving = state == SupervisorState::servoing || state == SupervisorState::converged;
    // The controller commands the arm through its own reference, which cppcheck does not follow.
    const bool commanded = arm_.commands() != commands_before;
    if (!moving) {
      check(v.isZero(0.0));
      // cppcheck-suppress knownConditionTrueFalse
      if (commanded) check(arm_.last_twist().isZero(0.0F));
      // cppcheck-suppress knownConditionTrueFalse
    } else if (commanded) {
      check(arm_.last_twist() == v.cast<float>());
    }
  }

  static bool within(const Twist<double>& v, const VelocityLimits<double>& limits) {
    // Saturation scales by limit / peak: a rounding of one part in 1e12 is no overshoot.
    const double slack = 1.0 + 1e-12;
    return v.head<3>().cwiseAbs().maxCoeff() <= limits.max_translation * slack &&
           v.tail<3>().cwiseAbs().maxCoeff() <= limits.max_rotation * slack;
  }

  void send_raw() {
    protocol::CanFrame frame;
    frame.id = in_.flag() ? static_cast<std::uint16_t>(in_.u16() & protocol::kMaxStandardId)
                          : protocol::id_of(kInputs[in_.choice(kInputCount)]);
    frame.length = static_cast<std::uint8_t>(in_.choice(protocol::kMaxClassicLength + 1U));
    for (std::uint8_t k = 0; k < frame.length; ++k) frame.data[k] = in_.byte();
    host_node_.send(frame);
    raw_frames_sent_ = true;
  }

  // Usually the next counter of the message's stream; sometimes a repeat or a jump.
  std::uint8_t counter_for(protocol::MessageIndex index) {
    std::uint8_t& next = counters_[static_cast<std::size_t>(index)];
    const unsigned how = in_.choice(8);
    const std::uint8_t counter =
        how < 6 ? next
                : static_cast<std::uint8_t>((next + in_.choice(protocol::kCounterModulus)) % protocol::kCounterModulus);
    next = protocol::next_counter(counter);
    return counter;
  }

  // Asks for a new session with a fuzzed nonce; the controller answers in its next step (or not,
  // while the arm may move).
  void open_session() {
    if (link_.open_session(static_cast<std::uint32_t>(in_.u64())).ok()) ++authentic_samples_sent_;
  }

  // Usually the next freshness value; sometimes a repeat (a replay) or a skip, within the low bits'
  // range or beyond it.
  std::uint32_t freshness_skip() {
    switch (in_.choice(16)) {
      case 14: return UINT32_MAX;
      case 15: return 1U + in_.u32() % 70000U;
      default: return 0U;
    }
  }

  // Sends the sample, or only its first frames (a sample cut short), authentic or forged.
  void send(protocol::MessageIndex index, const protocol::SignalValues<double>& values) {
    const std::uint8_t counter = counter_for(index);
    const std::uint32_t skip = freshness_skip();
    const bool forge = in_.choice(8) == 7;
    const protocol::EncodedSample sample = frames_.frames(index, values, counter, skip, forge);
    if (sample.status != protocol::FrameStatus::ok) return;
    const unsigned frames = in_.choice(8) == 0 ? 1U + in_.choice(sample.frame_count) : sample.frame_count;
    for (unsigned k = 0; k < frames; ++k) host_node_.send(sample.frames[k]);
    if (!forge) ++authentic_samples_sent_;
  }

  void send_fuzzed_sample() {
    const protocol::MessageIndex index = kInputs[in_.choice(kInputCount)];
    const protocol::MessageSpec& message = protocol::message(index);
    protocol::SignalValues<double> values{};
    for (std::uint8_t k = 0; k < message.signal_count; ++k) {
      const protocol::SignalSpec& signal = message.signals[k];
      if (signal.role != protocol::SignalRole::value) continue;
      // Short codes keep enumerations and small settings likely; long ones reach the whole range.
      values[k] = value_from_code(signal, in_.flag() ? in_.byte() : in_.u64());
    }
    send(index, values);
  }

  void send_command() {
    protocol::SignalValues<double> values{};
    values[protocol::kCommandCode] = static_cast<double>(in_.choice(5));
    send(protocol::kControllerCommand, values);
  }

  // The moments of a polygon of 3 to 10 fuzzed vertices in the central part of the image, as a
  // tracker measures them (MomentSample) or as the desired ones (DesiredMoments).
  void send_polygon_moments() {
    const std::size_t count = 3U + in_.choice(8);
    std::array<double, 10> x{};
    std::array<double, 10> y{};
    for (std::size_t k = 0; k < count; ++k) {
      x[k] = (static_cast<double>(in_.byte()) - 127.5) / 400.0;
      y[k] = (static_cast<double>(in_.byte()) - 127.5) / 400.0;
    }
    const MomentSet<double> moments = polygon_moments(x.data(), y.data(), count);
    const protocol::MomentValues<double> values = protocol::moment_signal_values(moments);
    if (!values.valid) return;
    send(in_.flag() ? protocol::kDesiredMoments : protocol::kMomentSample, values.values);
  }

  // A pose within half a metre and about a radian, as the edge tracker gives it (ObjectPose) or as
  // the desired one (DesiredPose).
  void send_pose() {
    protocol::PoseSample<double> pose;
    for (int k = 0; k < 3; ++k) {
      pose.translation(k) = (static_cast<double>(in_.byte()) - 127.5) / 255.0;
      pose.theta_u(k) = (static_cast<double>(in_.byte()) - 127.5) / 127.5;
    }
    pose.translation.z() = std::abs(pose.translation.z()) + 0.1;
    pose.inlier_ratio = static_cast<double>(in_.byte()) / 255.0;
    pose.residual_px = static_cast<double>(in_.byte()) / 10.0;
    pose.sites = static_cast<double>(in_.u16());
    send(in_.flag() ? protocol::kDesiredPose : protocol::kObjectPose, protocol::pose_signal_values(pose));
  }

  void script_arm() {
    switch (in_.choice(4)) {
      case 0: arm_.set_enable_answer(arm_status(in_.byte())); break;
      case 1: arm_.set_command_answer(arm_status(in_.byte())); break;
      case 2: arm_.set_read_answer(arm_status(in_.byte())); break;
      default: {
        const unsigned joint = in_.choice(hal::kJointCount);
        const std::uint8_t value = in_.byte();
        // NaN, far outside the limits, or a position in ±6.35 rad and a speed in ±3.2 rad/s.
        const float position = value == 255 ? std::nanf("") : (static_cast<float>(value) - 127.5F) / 20.0F;
        arm_.joints().position(joint) = position;
        arm_.joints().velocity(joint) = (static_cast<float>(in_.byte()) - 127.5F) / 40.0F;
      }
    }
  }

  void script_bus() {
    constexpr hal::BusState kStates[] = {hal::BusState::error_active, hal::BusState::error_passive,
                                         hal::BusState::bus_off};
    controller_node_.set_state(kStates[in_.choice(3)]);
  }

  ByteReader& in_;
  hal::SimulatedClock clock_{1000000};
  hal::LoopbackBus bus_;
  hal::LoopbackNode controller_node_;
  hal::LoopbackNode host_node_;
  ControllerLink link_;
  fuzz::ScriptedArm arm_;
  hal::SeededRandomSource random_;
  std::unique_ptr<app::Controller<double>> controller_;
  fuzz::HostFrames frames_;
  std::uint32_t session_ = 0;
  unsigned authentic_samples_sent_ = 0;
  bool raw_frames_sent_ = false;  // they may be authentic (the seeds' are real traffic of the key)
  unsigned plane_pose_work_ = 0;
  unsigned enables_ = 0;
  unsigned steps_ = 0;
  std::array<std::uint8_t, protocol::kMessageCount> counters_{};
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // Input: the seed of the controller's random source, its configuration (counter tolerance,
  // watchdog, frames per step, filters), the nonce of the link's first session request, then
  // records of (action, what the action needs); see Harness::run.
  ByteReader in(data, size);
  Harness harness(in);
  harness.run();
  return 0;
}
