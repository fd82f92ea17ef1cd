// The controller application: one bounded step of the control loop, the same code on a PC and on a
// microcontroller (it talks only to the HAL). Each step:
//
//   1. drain the bus (at most max_frames_per_step frames): reassemble, validate (E2E, ranges,
//      authenticator), apply commands and settings, keep the newest measurement of the active mode;
//      a stop acts at its first well-formed frame, authenticated or not;
//   2. supervise: bus state, measurement watchdog, tracking state, joint limits;
//   3. on a new measurement while servoing: features, L̂, control law (core), with the pose servo's
//      feed-forward ê_t when the host selected it (error_rate_estimator.hpp);
//   4. command the arm — zero velocity in any state but servoing/converged, and in the very step a
//      fault is raised;
//   5. publish the commanded velocity, the joint state, the heartbeat and the counters.
//
// A step may be called at a fixed rate or whenever a measurement arrives (lockstep simulation);
// between measurements the last velocity is held until the watchdog expires. No heap, no
// exceptions; every failure is a fault code, a refusal counter or both.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <utility>

#include "vservo/app/controller_config.hpp"
#include "vservo/app/controller_counters.hpp"
#include "vservo/core/error_rate_estimator.hpp"
#include "vservo/core/moment_servo.hpp"
#include "vservo/core/pose_servo.hpp"
#include "vservo/core/supervisor.hpp"
#include "vservo/hal/arm.hpp"
#include "vservo/hal/can_bus.hpp"
#include "vservo/hal/clock.hpp"
#include "vservo/hal/random_source.hpp"
#include "vservo/protocol/message_catalogue.hpp"
#include "vservo/protocol/moment_codec.hpp"
#include "vservo/protocol/pose_codec.hpp"
#include "vservo/protocol/sample_assembler.hpp"
#include "vservo/protocol/sample_authentication.hpp"
#include "vservo/protocol/normalised_moment_codec.hpp"
#include "vservo/protocol/stop_frame.hpp"
#include "vservo/protocol/wire_value.hpp"

namespace vservo::app {

using protocol::CommandCode;
using protocol::ServoMode;

// S is the scalar of the servo: double, float, or a fixed::Fixed<F> for a core without an FPU. An
// exact (fixed-point) S keeps the received and sent signals as their integer codes and converts
// each by integer arithmetic (protocol/wire_value.hpp), and takes the moments through their
// normalised form (protocol/normalised_moment_codec.hpp): its raw moments of order 3 … 6 underflow
// (docs/math.md, "Fixed point").
template <typename S>
class Controller {
  static constexpr bool kExact = std::numeric_limits<S>::is_exact;
  using Wire = protocol::WireScalar<S>;
  using Values = protocol::SignalValues<Wire>;
  using Sample = protocol::SampleAssembler<Wire>;
  using Moments = std::conditional_t<kExact, NormalisedMoments<S>, MomentSet<S>>;

 public:
  // `random` draws the session values (docs/protocol.md, "Authentication"): the first here.
  Controller(hal::CanBus& bus, hal::Arm& arm, const hal::Clock& clock, hal::RandomSource& random,
             const ControllerConfig<S>& config)
      : bus_(&bus),
        arm_(&arm),
        clock_(&clock),
        random_(&random),
        config_(config),
        config_valid_(config_.valid()),
        channel_(config_.key),
        receivers_(make_receivers(config.max_counter_delta, &channel_, std::make_index_sequence<kReceivedCount>{})) {
    if (!config_valid_) supervisor_.raise(protocol::FaultCode::not_configured);
    if (config_.install_filters) install_filters();
    start_session(0);
  }
  // The receivers point at the channel: a controller stays where it was built.
  Controller(const Controller&) = delete;
  Controller& operator=(const Controller&) = delete;
  Controller(Controller&&) = delete;
  Controller& operator=(Controller&&) = delete;
  ~Controller() = default;

  void step() {
    const std::uint64_t now = clock_->now_us();
    if (grace_pending_) {
      watchdog_start_us_ = now;  // the first step after the enabling one (see enable())
      grace_pending_ = false;
    }
    const bool fresh = drain(now);
    supervise(now);
    if (fresh && supervisor_.motion_allowed()) servo();
    if (!supervisor_.motion_allowed()) {
      velocity_.setZero();
      error_rate_.reset();  // a fault, a disable: the next servo step starts the estimate afresh
    }
    command_arm();
    publish(now);
    protocol::count(counters_.steps);
  }

  SupervisorState state() const { return supervisor_.state(); }
  protocol::FaultCode fault() const { return supervisor_.fault(); }
  ServoMode mode() const { return mode_; }
  const Twist<S>& velocity() const { return velocity_; }
  S error_norm() const { return error_norm_; }
  // s − s* of the last servo step (moment features or 2½D features), for logs and telemetry.
  const FeatureVector<S>& error() const { return error_; }
  const ControllerCounters& counters() const { return counters_; }
  const ControllerConfig<S>& config() const { return config_; }
  std::uint32_t session() const { return channel_.session(); }
  const MomentServo<S>& moment_servo() const { return moment_servo_; }
  // ê_t, the pose servo's estimate of ∂e/∂t (zero unless feed-forward is on and running).
  const FeatureVector<S>& error_rate() const { return error_rate_.rate(); }

 private:
  // --- 1. receive ---------------------------------------------------------------------------
  bool drain(std::uint64_t now) {
    bool fresh = false;
    hal::ReceivedFrame received;
    for (std::uint16_t k = 0; k < config_.max_frames_per_step && bus_->receive(received); ++k) {
      fresh = route(received.frame, arrival_time(received.timestamp_us, now)) || fresh;
    }
    return fresh;
  }

  // When a frame arrived, for the watchdog: the measurement's age counts from its arrival, not
  // from the step that happened to drain it, so a fault comes at most W + 1/2 periods after the
  // last measurement (plus one step) whatever the phase between tracker and controller. A backend
  // that does not stamp (0) or stamps on another clock (a time after now) falls back to the drain
  // time.
  static std::uint64_t arrival_time(std::uint64_t stamped_us, std::uint64_t now) {
    return stamped_us != 0 && stamped_us <= now ? stamped_us : now;
  }

  // Returns true when the frame completed a measurement of the active mode. Out of line: the
  // image's stack report gives the receive path by this name (tests/target/CMakeLists.txt).
  [[gnu::noinline]] bool route(const protocol::CanFrame& frame, std::uint64_t now) {
    if (protocol::is_stop_frame(frame)) emergency_stop();
    return route_to(frame, now, std::make_index_sequence<kReceivedCount>{});
  }

  // A stop is always honoured (docs/safety.md): its first frame stops the arm whoever sent it and
  // whatever its counter or authenticator — stopping is never dangerous. Every other command waits
  // for its sample to be complete and authentic.
  // Idempotent: the stop's first frame and then its complete sample stop the arm once.
  void emergency_stop() {
    velocity_.setZero();
    if (emergency_stopped_) return;
    emergency_stopped_ = true;
    arm_->emergency_stop();
    supervisor_.raise(protocol::FaultCode::emergency_stop);
  }

  // The table unrolled at compile time, one identifier test per received message, so that every
  // handler is a direct call: no call through a pointer, and the image's stack has a static bound
  // (docs/target.md).
  template <std::size_t... K>
  bool route_to(const protocol::CanFrame& frame, std::uint64_t now, std::index_sequence<K...> /*k*/) {
    bool fresh = false;
    const bool known = ((frame.id == protocol::id_of(kReceived[K].message) && feed<K>(frame, now, fresh)) || ...);
    if (!known) protocol::count(counters_.rx.unknown_id);
    return fresh;
  }

  // Feeds a frame of received message K to its assembler and a complete sample to its handler;
  // true (the frame was K's) in every case.
  template <std::size_t K>
  bool feed(const protocol::CanFrame& frame, std::uint64_t now, bool& fresh) {
    if (receivers_[K].accept(frame, counters_.rx) == protocol::SampleEvent::complete) {
      constexpr Handler handle = kReceived[K].handle;
      fresh = (this->*handle)(receivers_[K], now);
    }
    return true;
  }

  void install_filters() {
    std::array<hal::CanFilter, kReceivedCount> filters{};
    for (std::size_t k = 0; k < kReceivedCount; ++k) {
      filters[k] = {protocol::id_of(kReceived[k].message), protocol::kMaxStandardId};
    }
    bus_->set_filters(filters.data(), filters.size());
  }

  // A cleared fault starts the measurement streams afresh: their next samples are accepted as the
  // new counter references (docs/protocol.md, "Receiving").
  void reset_measurement_streams() {
    for (std::size_t k = 0; k < kReceivedCount; ++k) {
      if (kReceived[k].stream == Stream::measurement) receivers_[k].reset();
    }
  }

  void refuse() { protocol::count(counters_.commands_refused); }

  // --- the handlers of complete samples: true when a measurement of the active mode came ------
  // Signal K of message M of a received sample, as S or as an integer.
  template <protocol::MessageIndex M, int K>
  static S value(const Sample& sample) {
    return protocol::signal_value<S, M, K>(sample.values());
  }
  template <protocol::MessageIndex M, int K>
  static std::int64_t integer(const Sample& sample) {
    return protocol::signal_integer<S, M, K>(sample.values());
  }

  bool on_command(const Sample& sample, std::uint64_t /*now*/) {
    const auto code = static_cast<CommandCode>(integer<protocol::kControllerCommand, protocol::kCommandCode>(sample));
    switch (code) {
      case CommandCode::enable: enable(); break;
      case CommandCode::disable: supervisor_.disable(); break;
      case CommandCode::stop: emergency_stop(); break;
      case CommandCode::clear_fault: clear_fault(); break;
      case CommandCode::none: refuse(); break;
    }
    return false;
  }

  // An authenticated reset, and only with the arm at standstill: a latched fault never clears under
  // a moving arm, and clearing never restarts it (an enable must follow).
  void clear_fault() {
    if (!config_valid_ || !at_standstill() || !supervisor_.clear_fault()) {
      refuse();
      return;
    }
    emergency_stopped_ = false;
    stopping_ = false;  // standstill is monitored afresh from here
    reset_measurement_streams();
    error_rate_.reset();
  }

  bool at_standstill() {
    hal::JointState now;
    return arm_->read_joint_state(now) == hal::ArmStatus::ok && still(now.velocity);
  }

  // Every joint slower than the standstill speed (docs/safety.md).
  bool still(const hal::JointVector& velocity) const {
    return velocity.allFinite() && (velocity.cwiseAbs().array() <= config_.standstill_joint_speed).all();
  }

  void enable() {
    if (supervisor_.state() != SupervisorState::idle) {
      refuse();
      return;
    }
    if (!law_offered()) {
      supervisor_.raise(protocol::FaultCode::law_not_offered);
      return;
    }
    if (!prepare_reference()) {
      supervisor_.raise(protocol::FaultCode::not_configured);
      return;
    }
    if (arm_->enable() != hal::ArmStatus::ok) {
      supervisor_.raise(protocol::FaultCode::arm_fault);
      return;
    }
    supervisor_.enable();
    // The grace period starts when servoing does: preparing the reference (select_invariants, 66
    // SVDs) takes a while on a small target, and the tracker sends its first image only then.
    // It starts again at the next step: the enabling step's own remaining work and what the port
    // does after it (a simulated arm's integration, tens of ms under emulation) are no time the
    // tracker had, so the first image gets W whole periods from a step the host can act on.
    watchdog_start_us_ = clock_->now_us();
    grace_pending_ = true;
    measured_since_enable_ = false;
    velocity_.setZero();
    error_rate_.reset();
  }

  // The selected moment law is one this controller computes: a fixed-point S takes the moments in
  // their normalised form, on which the plane-pose law is not offered (moment_servo.hpp).
  bool law_offered() const {
    if constexpr (kExact) {
      return mode_ != ServoMode::moments || MomentServo<S>::offered_on_normalised_moments(config_.moments.law);
    } else {
      return true;
    }
  }

  // The reference of the selected mode, computed once per enable (select_invariants runs 66 SVDs:
  // too heavy for every step, fine once).
  bool prepare_reference() {
    if (mode_ == ServoMode::moments) {
      return has_desired_moments_ &&
             moment_servo_.set_desired(desired_moments_, config_.desired_depth, config_.moments) == FeatureStatus::ok;
    }
    if (mode_ == ServoMode::pose) return has_desired_pose_;
    return false;
  }

  // The largest integer S holds: a fixed-point S's integer part; beyond any 16-bit signal otherwise.
  static constexpr std::int64_t largest_integer() {
    if constexpr (kExact) {
      return static_cast<std::int64_t>(std::numeric_limits<S>::max());
    } else {
      return static_cast<std::int64_t>(std::uint64_t{1} << 32U);
    }
  }
  static constexpr std::int64_t kLargestInteger = largest_integer();

  bool settings_locked() const { return supervisor_.motion_allowed(); }

  bool on_select_mode(const Sample& sample, std::uint64_t /*now*/) {
    using protocol::kSelectMode;
    const auto requested = static_cast<ServoMode>(integer<kSelectMode, protocol::kSelectServoMode>(sample));
    const auto first = static_cast<int>(integer<kSelectMode, protocol::kSelectFirstInvariant>(sample));
    const auto second = static_cast<int>(integer<kSelectMode, protocol::kSelectSecondInvariant>(sample));
    const bool automatic = first == 0 && second == 0;
    if (settings_locked() || requested == ServoMode::none ||
        (!automatic && (first == 0 || second == 0 || first == second))) {
      refuse();
      return false;
    }
    mode_ = requested;
    config_.feed_forward = integer<kSelectMode, protocol::kSelectFeedForward>(sample) != 0;
    error_rate_.reset();
    config_.moments.symmetry =
        integer<kSelectMode, protocol::kSelectSymmetry>(sample) != 0 ? ObjectSymmetry::centro_symmetric
                                                                    : ObjectSymmetry::non_symmetric;
    config_.moments.model =
        static_cast<InteractionModel>(static_cast<int>(integer<kSelectMode, protocol::kSelectInteraction>(sample)));
    config_.moments.automatic_invariants = automatic;
    config_.moments.law =
        integer<kSelectMode, protocol::kSelectMomentLaw>(sample) != 0 ? MomentLaw::plane_pose
                                                                     : MomentLaw::decoupled_features;
    if (!automatic) {
      config_.moments.first = static_cast<Invariant>(first - 1);
      config_.moments.second = static_cast<Invariant>(second - 1);
    }
    return false;
  }

  bool on_set_gain(const Sample& sample, std::uint64_t /*now*/) {
    using protocol::kSetGain;
    const AdaptiveGain<S> gain{value<kSetGain, protocol::kGainZero>(sample), value<kSetGain, protocol::kGainInfinity>(sample),
                               value<kSetGain, protocol::kGainSlope>(sample)};
    if (settings_locked() || !gain.valid() || !config_.installation.allow(gain)) {
      refuse();
      return false;
    }
    config_.law.gain = gain;
    return false;
  }

  // A condition bound beyond a fixed-point S's range becomes its largest value (a tighter bound).
  bool on_set_limits(const Sample& sample, std::uint64_t /*now*/) {
    using protocol::kSetLimits;
    const VelocityLimits<S> limits{value<kSetLimits, protocol::kMaxLinearSpeed>(sample),
                                   value<kSetLimits, protocol::kMaxAngularSpeed>(sample)};
    const std::int64_t bound = integer<kSetLimits, protocol::kMaxCondition>(sample);
    const S condition = bound < kLargestInteger ? static_cast<S>(bound) : static_cast<S>(kLargestInteger);
    if (settings_locked() || !limits.valid() || !config_.installation.allow(limits) || !(condition >= S(1))) {
      refuse();
      return false;
    }
    config_.law.limits = limits;
    config_.law.max_condition_number = condition;
    return false;
  }

  bool on_set_target(const Sample& sample, std::uint64_t /*now*/) {
    using protocol::kSetTarget;
    const S depth = value<kSetTarget, protocol::kTargetDepth>(sample);
    const std::int64_t steps = integer<kSetTarget, protocol::kTargetSteps>(sample);
    const std::int64_t watchdog = integer<kSetTarget, protocol::kTargetWatchdog>(sample);
    if (settings_locked() || !(depth > S(0)) || steps < 1 || watchdog < 1) {
      refuse();
      return false;
    }
    config_.desired_depth = depth;
    config_.convergence_threshold = value<kSetTarget, protocol::kTargetThreshold>(sample);
    config_.convergence_steps = static_cast<std::uint8_t>(steps);
    config_.watchdog_periods = static_cast<std::uint8_t>(watchdog);
    return false;
  }

  // The moments of a complete MomentSample or DesiredMoments sample; false (and `out` unchanged)
  // when they describe no object.
  static bool decode_moments(const Sample& sample, Moments& out) {
    if constexpr (kExact) {
      Moments decoded{};
      if (!protocol::normalised_moments_from_frames(sample.message(), sample.payloads(), decoded)) return false;
      out = decoded;
      return true;
    } else {
      const protocol::DecodedMoments<S> decoded = protocol::moments_from_signal_values(sample.values());
      if (decoded.valid) out = decoded.moments;
      return decoded.valid;
    }
  }

  // An ObjectPose or DesiredPose sample (the two messages share their signals).
  static protocol::PoseSample<S> decode_pose(const Sample& sample) {
    if constexpr (kExact) {
      constexpr protocol::MessageIndex kPose = protocol::kObjectPose;
      protocol::PoseSample<S> pose;
      pose.translation << value<kPose, protocol::kPoseTx>(sample), value<kPose, protocol::kPoseTy>(sample),
          value<kPose, protocol::kPoseTz>(sample);
      pose.theta_u << value<kPose, protocol::kPoseTux>(sample), value<kPose, protocol::kPoseTuy>(sample),
          value<kPose, protocol::kPoseTuz>(sample);
      pose.inlier_ratio = value<kPose, protocol::kPoseInlierRatio>(sample);
      pose.residual_px = value<kPose, protocol::kPoseResidual>(sample);
      pose.sites = static_cast<S>(integer<kPose, protocol::kPoseSites>(sample) < kLargestInteger
                                      ? integer<kPose, protocol::kPoseSites>(sample)
                                      : kLargestInteger);
      return pose;
    } else {
      return protocol::pose_from_signal_values(sample.values());
    }
  }

  bool on_desired_moments(const Sample& sample, std::uint64_t /*now*/) {
    if (settings_locked()) {
      refuse();
      return false;
    }
    has_desired_moments_ = decode_moments(sample, desired_moments_);
    if (!has_desired_moments_) refuse();
    return false;
  }

  bool on_desired_pose(const Sample& sample, std::uint64_t /*now*/) {
    if (settings_locked()) {
      refuse();
      return false;
    }
    desired_pose_ = decode_pose(sample);
    has_desired_pose_ = pose_is_valid(desired_pose_.translation, desired_pose_.theta_u);
    if (!has_desired_pose_) refuse();
    return false;
  }

  bool on_moment_sample(const Sample& sample, std::uint64_t now) {
    if (mode_ != ServoMode::moments) return false;
    if (!decode_moments(sample, moments_)) {
      invalid_measurement_ = true;
      return false;
    }
    return accept_measurement(now);
  }

  bool on_pose_sample(const Sample& sample, std::uint64_t now) {
    if (mode_ != ServoMode::pose) return false;
    pose_ = decode_pose(sample);
    return accept_measurement(now);
  }

  bool accept_measurement(std::uint64_t now) {
    last_measurement_us_ = now;
    measured_since_enable_ = true;
    protocol::count(counters_.measurements);
    return true;
  }

  // A new session, asked for by a host that starts (its freshness counters start at 0 again).
  // Refused while the arm may move: the session that is servoing stays until it stops.
  bool on_session_request(const Sample& sample, std::uint64_t /*now*/) {
    if (supervisor_.motion_allowed()) {
      refuse();
      return false;
    }
    start_session(halves_to_u32(integer<protocol::kSessionRequest, protocol::kRequestNonceLow>(sample),
                                integer<protocol::kSessionRequest, protocol::kRequestNonceHigh>(sample)));
    return false;
  }

  // An arm node asks where the CameraVelocity stream is (docs/protocol.md, "Arm nodes"): answered
  // in this step's publish, at any time — it changes nothing here, and the answer only tells the
  // key's holder what it could compute itself. Several requests in one step: the last is answered.
  bool on_arm_join_request(const Sample& sample, std::uint64_t /*now*/) {
    join_nonce_ = halves_to_u32(integer<protocol::kArmJoinRequest, protocol::kJoinRequestNonceLow>(sample),
                                integer<protocol::kArmJoinRequest, protocol::kJoinRequestNonceHigh>(sample));
    join_pending_ = true;
    return false;
  }

  static std::uint32_t halves_to_u32(std::int64_t low, std::int64_t high) {
    return static_cast<std::uint32_t>(low) | (static_cast<std::uint32_t>(high) << 16U);
  }
  // A 32-bit value as the two 16-bit integer signals the catalogue carries it in.
  template <protocol::MessageIndex M, int Low, int High>
  static void put_halves(Values& v, std::uint32_t value) {
    protocol::set_signal_integer<S, M, Low>(v, value & 0xFFFFU);
    protocol::set_signal_integer<S, M, High>(v, value >> 16U);
  }

  // Draws a session value (never 0, the handshake's) and forgets every freshness reference; the
  // announcement goes out in this step's publish. `nonce` is the request's (0 at boot).
  void start_session(std::uint32_t nonce) {
    std::uint32_t drawn = 0;
    while (drawn == 0) drawn = random_->random_u32();
    channel_.set_session(drawn);
    for (auto& receiver : receivers_) receiver.start_session();
    announced_nonce_ = nonce;
    announce_freshness_ = 0;
    velocity_freshness_ = 0;
    announce_pending_ = true;
    protocol::count(counters_.sessions_started);
  }

  bool on_tracking_status(const Sample& sample, std::uint64_t /*now*/) {
    const auto tracking = static_cast<protocol::TrackingState>(
        static_cast<int>(integer<protocol::kTrackingStatus, protocol::kTrackingState>(sample)));
    if (tracking == protocol::TrackingState::lost && supervisor_.motion_allowed()) {
      supervisor_.raise(protocol::FaultCode::tracking_lost);
    }
    return false;
  }

  // --- the messages the controller receives, once: each has its SampleAssembler (receivers_[k]),
  // its acceptance filter and the handler of its complete samples, all from this table -----------
  enum class Stream : std::uint8_t {
    setting,      // commands and set-points, on event: no lost sample tolerated
    measurement,  // every image: up to max_counter_delta, restarted when a fault is cleared
    status,       // the tracker's state: up to max_counter_delta
    handshake,    // session and join requests: any counter (a new node counts from anywhere)
  };
  using Handler = bool (Controller::*)(const Sample&, std::uint64_t);
  struct Received {
    protocol::MessageIndex message;
    Stream stream;
    Handler handle;
  };
  static constexpr Received kReceived[] = {
      {protocol::kControllerCommand, Stream::setting, &Controller::on_command},
      {protocol::kSessionRequest, Stream::handshake, &Controller::on_session_request},
      {protocol::kArmJoinRequest, Stream::handshake, &Controller::on_arm_join_request},
      {protocol::kSelectMode, Stream::setting, &Controller::on_select_mode},
      {protocol::kSetGain, Stream::setting, &Controller::on_set_gain},
      {protocol::kSetLimits, Stream::setting, &Controller::on_set_limits},
      {protocol::kSetTarget, Stream::setting, &Controller::on_set_target},
      {protocol::kDesiredMoments, Stream::setting, &Controller::on_desired_moments},
      {protocol::kDesiredPose, Stream::setting, &Controller::on_desired_pose},
      {protocol::kMomentSample, Stream::measurement, &Controller::on_moment_sample},
      {protocol::kObjectPose, Stream::measurement, &Controller::on_pose_sample},
      {protocol::kTrackingStatus, Stream::status, &Controller::on_tracking_status},
  };
  static constexpr std::size_t kReceivedCount = sizeof(kReceived) / sizeof(kReceived[0]);
  static_assert(kReceivedCount <= hal::kMaxCanFilters, "one acceptance filter per received message");

  static constexpr bool received_by_controller() {
    // NOLINTNEXTLINE(readability-use-anyofallof): std::all_of is constexpr only from C++20
    for (const Received& r : kReceived) {
      if (protocol::message(r.message).receiver != protocol::Node::controller) return false;
    }
    return true;
  }
  static_assert(received_by_controller(), "the table lists what the catalogue sends to the controller");

  // The E2E counter step a receiver tolerates (AUTOSAR's MaxDeltaCounter).
  static constexpr std::uint8_t counter_delta(Stream stream, std::uint8_t max_counter_delta) {
    if (stream == Stream::handshake) return protocol::kCounterModulus - 1U;
    return stream == Stream::setting ? std::uint8_t{1} : max_counter_delta;
  }

  template <std::size_t... K>
  static std::array<Sample, kReceivedCount> make_receivers(std::uint8_t max_counter_delta,
                                                                                 const protocol::SecureChannel* channel,
                                                                                 std::index_sequence<K...> /*k*/) {
    return {{Sample(protocol::message(kReceived[K].message),
                                          counter_delta(kReceived[K].stream, max_counter_delta), channel)...}};
  }

  // --- 2. supervise -------------------------------------------------------------------------
  void supervise(std::uint64_t now) {
    if (bus_->state() == hal::BusState::bus_off) supervisor_.raise(protocol::FaultCode::bus_off);
    // A bus that takes no frame (its transmit queue stays full, the interface is down) is as good
    // as off: nobody sees the controller's state, and a bus-driven arm gets no command. Tolerated
    // for as many steps as a silent measurement stream (W), then a bus-off fault.
    if (unsent_velocity_steps_ > config_.watchdog_periods && supervisor_.motion_allowed()) {
      supervisor_.raise(protocol::FaultCode::bus_off);
    }
    if (invalid_measurement_ && supervisor_.motion_allowed())
      supervisor_.raise(protocol::FaultCode::invalid_measurement);
    invalid_measurement_ = false;
    if (supervisor_.motion_allowed()) {
      // The watchdog runs from the newer of the last measurement and the enable.
      // Stale once W½ periods have passed: half a period of margin keeps a step that wakes a little
      // late (or early) from deciding alone, so W silent periods are tolerated and the fault comes
      // at the next step, on a real clock as in lockstep.
      // The first measurement after an enable may take longer: the host takes its first image
      // once it has seen the controller servoing (under emulation, or on a loaded machine, more
      // than W periods). Until it comes nothing moves (there is nothing to servo on).
      const bool first = !measured_since_enable_;
      const std::uint64_t since = last_measurement_us_ > watchdog_start_us_ ? last_measurement_us_ : watchdog_start_us_;
      std::uint64_t limit_x2 = (2U * static_cast<std::uint64_t>(config_.watchdog_periods) + 1U) * config_.period_us;
      if (first && limit_x2 < 2U * std::uint64_t{config_.first_measurement_grace_us}) {
        limit_x2 = 2U * std::uint64_t{config_.first_measurement_grace_us};
      }
      const std::uint64_t age = now > since ? now - since : 0U;  // an enable in this very step starts after `now`
      if (2U * age >= limit_x2) {
        protocol::count(counters_.stale_measurements);
        supervisor_.raise(protocol::FaultCode::stale_measurement);
      }
    }
    check_joints(now);
  }

  void check_joints(std::uint64_t now) {
    if (arm_->read_joint_state(joints_) != hal::ArmStatus::ok) {
      if (supervisor_.motion_allowed()) supervisor_.raise(protocol::FaultCode::arm_fault);
      return;
    }
    monitor_standstill(now);
    const bool inside = (joints_.position.array() >= config_.joint_lower.array()).all() &&
                        (joints_.position.array() <= config_.joint_upper.array()).all();
    const bool slow_enough = (joints_.velocity.cwiseAbs().array() <= config_.max_joint_speed.array()).all();
    const bool finite = joints_.position.allFinite() && joints_.velocity.allFinite();
    if (supervisor_.motion_allowed() && !(inside && slow_enough && finite)) {
      supervisor_.raise(protocol::FaultCode::joint_limit);
    }
  }

  // After a stop (a fault, a disable, or idle from the start) the arm was told zero velocity; it
  // must be at standstill within its stopping time. One that goes on moving disobeys its commands:
  // its emergency stop (category 0) and an arm fault, once per stop.
  void monitor_standstill(std::uint64_t now) {
    if (supervisor_.motion_allowed()) {
      stopping_ = false;
      return;
    }
    if (!stopping_) {
      stopping_ = true;
      standstill_violated_ = false;
      stopped_since_us_ = now;
    }
    if (still(joints_.velocity) || standstill_violated_ || now - stopped_since_us_ < config_.standstill_timeout_us) {
      return;
    }
    standstill_violated_ = true;
    protocol::count(counters_.standstill_violations);
    supervisor_.raise(protocol::FaultCode::arm_fault);
    emergency_stop();
  }

  // --- 3. servo -----------------------------------------------------------------------------
  void servo() {
    if constexpr (kExact) fixed::clear_saturation();  // the moment servo reads it as its NaN (moment_servo.hpp)
    ControlCommand<S> command;
    if (mode_ == ServoMode::moments) {
      const MomentServoStep<S> out = moment_servo_.step(moments_, config_.law);
      if (out.feature_status != FeatureStatus::ok) {
        supervisor_.raise(protocol::FaultCode::invalid_measurement);
        return;
      }
      error_ = out.error;
      error_norm_ = out.error_norm;
      command = out.command;
    } else {
      if (!(pose_.inlier_ratio >= config_.min_inlier_ratio)) {
        supervisor_.raise(protocol::FaultCode::invalid_measurement);
        return;
      }
      const PoseFeatures<S> f =
          pose_features(pose_.translation, pose_.theta_u, desired_pose_.translation, desired_pose_.theta_u);
      if (!f.valid) {
        supervisor_.raise(protocol::FaultCode::invalid_measurement);
        return;
      }
      error_ = f.error;
      error_norm_ = f.error.norm();
      command = compute_velocity(f.error, f.interaction, config_.law, estimate_error_rate(f.error));
      if (command.status == ControlStatus::ok && config_.feed_forward) {
        error_rate_.commanded(f.interaction, command.velocity);
      }
    }
    if (command.status != ControlStatus::ok) {
      supervisor_.raise(protocol::FaultCode::ill_conditioned);
      return;
    }
    velocity_ = command.velocity;
    supervisor_.observe_error(error_norm_, config_.convergence_threshold, config_.convergence_steps);
  }

  // ê_t with the new measurement, zero when feed-forward is off. The estimator's difference holds
  // for two measurements one period apart with the velocity of the step between them acting:
  // a measurement lost (its arrival more than 1.5 periods after the previous one) or overwritten
  // by a newer one in the same step restarts it. Δt is the period, not the arrival difference:
  // the tracker takes its images a period apart, and the time it takes to measure them (which
  // shifts the arrivals) is not a time the camera moved.
  FeatureVector<S> estimate_error_rate(const FeatureVector<S>& error) {
    const std::uint32_t measurements = counters_.measurements - measurements_at_servo_;
    const std::uint64_t gap = last_measurement_us_ - servo_measurement_us_;
    measurements_at_servo_ = counters_.measurements;
    servo_measurement_us_ = last_measurement_us_;
    if (!config_.feed_forward) return FeatureVector<S>::Zero();
    if (error_rate_.has_previous() && (measurements != 1U || 2U * gap > 3U * std::uint64_t{config_.period_us})) {
      error_rate_.reset();
      protocol::count(counters_.error_rate_restarts);
    }
    const S dt = period_seconds(config_.period_us);
    if (error_rate_.update(error, dt, config_.error_rate) == ErrorRateStatus::clamped) {
      protocol::count(counters_.error_rate_clamps);
    }
    return error_rate_.rate();
  }

  // The period in seconds. In fixed point 10⁻⁶ is below an ulp (2⁻²⁰ = 9.5e-7 in Q11.20, 0 in
  // Q15.16 after rounding), so the microseconds are divided in two steps of 1000, each exact in the
  // format's integer part: ms / 1000 + (µs mod 1000) / 1000 / 1000.
  static S period_seconds(std::uint32_t period_us) {
    if constexpr (kExact) {
      const S thousand(1000);
      return static_cast<S>(period_us / 1000U) / thousand + static_cast<S>(period_us % 1000U) / thousand / thousand;
    } else {
      return static_cast<S>(period_us) * S(1e-6);
    }
  }

  // --- 4. command ---------------------------------------------------------------------------
  void command_arm() {
    if (!arm_->enabled()) return;
    const hal::ArmStatus status = arm_->command_camera_velocity(velocity_.template cast<float>());
    if (status != hal::ArmStatus::ok && supervisor_.motion_allowed()) {
      supervisor_.raise(protocol::FaultCode::arm_fault);
      velocity_.setZero();
      arm_->command_camera_velocity(hal::CameraTwist::Zero());
    }
  }

  // --- 5. publish ---------------------------------------------------------------------------
  void publish(std::uint64_t now) {
    using namespace protocol;
    Values v{};
    put_six<kCameraVelocity, kVx>(v, velocity_);
    const bool velocity_sent = send(message(kCameraVelocity), v, velocity_counter_, velocity_freshness_);
    unsent_velocity_steps_ = velocity_sent ? 0U : unsent_velocity_steps_ + 1U;
    if (arm_->measures_joints() && due(now, next_joint_position_us_, config_.joint_position_period_us)) {
      publish_joint_position();
    }

    const bool changed = supervisor_.state() != published_state_ || supervisor_.fault() != published_fault_;
    if (changed || due(now, next_heartbeat_us_, config_.heartbeat_period_us)) publish_heartbeat();
    if (due(now, next_joint_velocity_us_, config_.joint_velocity_period_us)) {
      v = {};
      put_six<kJointVelocity, kQd1>(v, joints_.velocity);
      send(message(kJointVelocity), v, joint_velocity_counter_);
    }
    if (due(now, next_counters_us_, config_.counters_period_us)) publish_counters();
    if (announce_pending_ || due(now, next_announce_us_, config_.counters_period_us)) publish_announce();
    if (join_pending_) publish_arm_join_announce();
  }

  // The newest joint state, read after the command: the step's own read (before the servo) is the
  // same on a real arm, but an arm simulated in lockstep has moved by one period here, and the
  // simulated camera must render the next image at that pose. A failed read keeps the last state
  // (supervise() has already raised the fault).
  void publish_joint_position() {
    using namespace protocol;
    hal::JointState newest;
    if (arm_->read_joint_state(newest) == hal::ArmStatus::ok) joints_ = newest;
    Values v{};
    put_six<kJointPosition, kQ1>(v, joints_.position);
    send(message(kJointPosition), v, joint_position_counter_);
  }

  void publish_arm_join_announce() {
    using namespace protocol;
    Values v{};
    put_halves<kArmJoinAnnounce, kJoinSessionLow, kJoinSessionHigh>(v, channel_.session());
    put_halves<kArmJoinAnnounce, kJoinVelocityFreshnessLow, kJoinVelocityFreshnessHigh>(v, velocity_freshness_);
    put_halves<kArmJoinAnnounce, kJoinEchoedNonceLow, kJoinEchoedNonceHigh>(v, join_nonce_);
    send(message(kArmJoinAnnounce), v, join_announce_counter_);
    join_pending_ = false;
  }

  void publish_announce() {
    using namespace protocol;
    Values v{};
    put_halves<kSessionAnnounce, kAnnounceSessionLow, kAnnounceSessionHigh>(v, channel_.session());
    put_halves<kSessionAnnounce, kAnnounceNonceLow, kAnnounceNonceHigh>(v, announced_nonce_);
    send(message(kSessionAnnounce), v, announce_counter_);
    announce_pending_ = false;
  }

  void publish_heartbeat() {
    using namespace protocol;
    Values v{};
    set_signal_integer<S, kControllerHeartbeat, kHeartbeatState>(v, static_cast<std::int64_t>(supervisor_.state()));
    set_signal_integer<S, kControllerHeartbeat, kHeartbeatMode>(v, static_cast<std::int64_t>(mode_));
    set_signal_integer<S, kControllerHeartbeat, kHeartbeatFault>(v, static_cast<std::int64_t>(supervisor_.fault()));
    set_signal_integer<S, kControllerHeartbeat, kHeartbeatSteps>(v, counters_.steps % 65536U);
    constexpr S norm_limit = static_cast<S>(message(kControllerHeartbeat).signals[kHeartbeatErrorNorm].maximum);
    set_signal_value<S, kControllerHeartbeat, kHeartbeatErrorNorm>(v, error_norm_ < norm_limit ? error_norm_ : norm_limit);
    // A state change counts as published once its heartbeat went out: one lost in a full queue
    // is sent again at the next step.
    if (!send(message(kControllerHeartbeat), v, heartbeat_counter_)) return;
    published_state_ = supervisor_.state();
    published_fault_ = supervisor_.fault();
  }

  void publish_counters() {
    using namespace protocol;
    const ReceiveCounters& rx = counters_.rx;
    const std::uint32_t values[] = {rx.crc_errors,
                                    rx.counter_repeats,
                                    rx.counter_jumps,
                                    rx.wrong_length + rx.bad_frame_index,
                                    rx.unknown_id,
                                    rx.partial_samples,
                                    rx.out_of_range,
                                    counters_.stale_measurements,
                                    counters_.send_failures + bus_->counters().error_frames,
                                    rx.authentication_failures,
                                    counters_.sessions_started,
                                    counters_.standstill_violations};
    Values v{};
    put_counts(v, values, std::make_index_sequence<sizeof(values) / sizeof(values[0])>{});
    send(message(kFaultCounters), v, counters_counter_);
  }

  // Six consecutive signals of message M from First on: a twist or a joint vector.
  template <protocol::MessageIndex M, int First, typename Vector>
  static void put_six(Values& v, const Vector& x) {
    put_each<M, First>(v, x, std::make_index_sequence<6>{});
  }
  template <protocol::MessageIndex M, int First, typename Vector, std::size_t... K>
  static void put_each(Values& v, const Vector& x, std::index_sequence<K...> /*k*/) {
    (protocol::set_signal_value<S, M, First + static_cast<int>(K)>(v, static_cast<S>(x(static_cast<int>(K)))), ...);
  }

  // The FaultCounters signals from kCrcErrors on, each saturated to its 16 bits on the wire.
  template <std::size_t... K>
  static void put_counts(Values& v, const std::uint32_t* counts, std::index_sequence<K...> /*k*/) {
    (protocol::set_signal_integer<S, protocol::kFaultCounters, protocol::kCrcErrors + static_cast<int>(K)>(
         v, counts[K] < 65535U ? counts[K] : 65535U),
     ...);
  }

  // Whether a periodic message is due at `now`; if so, schedules the next one a period later.
  static bool due(std::uint64_t now, std::uint64_t& next_due, std::uint32_t period) {
    if (now < next_due) return false;
    next_due = now + period;
    return true;
  }

  // True when every frame of the sample went out. The handshake messages share one freshness
  // count (their receivers check none); a session-bound stream passes its own.
  bool send(const protocol::MessageSpec& message, const Values& values, std::uint8_t& counter) {
    return send(message, values, counter, announce_freshness_);
  }
  bool send(const protocol::MessageSpec& message, const Values& values, std::uint8_t& counter,
            std::uint32_t& freshness) {
    protocol::EncodedSample sample = protocol::encode_sample(message, values, counter);
    counter = protocol::next_counter(counter);
    if (sample.status != protocol::FrameStatus::ok) {
      protocol::count(counters_.send_failures);
      return false;
    }
    if (message.authenticated()) protocol::authenticate(message, sample.frames.data(), channel_, freshness++);
    bool sent = true;
    for (std::uint8_t k = 0; k < sample.frame_count; ++k) {
      if (bus_->send(sample.frames[k]) != hal::SendStatus::ok) {
        protocol::count(counters_.send_failures);
        sent = false;
      }
    }
    return sent;
  }

  hal::CanBus* bus_;
  hal::Arm* arm_;
  const hal::Clock* clock_;
  hal::RandomSource* random_;
  ControllerConfig<S> config_;
  bool config_valid_ = false;
  protocol::SecureChannel channel_;  // the key and the current session; before receivers_
  Supervisor supervisor_;
  ControllerCounters counters_;

  std::array<Sample, kReceivedCount> receivers_;

  ServoMode mode_ = ServoMode::none;
  MomentServo<S> moment_servo_;
  ErrorRateEstimator<S> error_rate_;
  std::uint32_t measurements_at_servo_ = 0;  // counters_.measurements at the last servo step
  std::uint64_t servo_measurement_us_ = 0;   // arrival of the measurement of the last servo step
  Moments desired_moments_{};
  bool has_desired_moments_ = false;
  protocol::PoseSample<S> desired_pose_{};
  bool has_desired_pose_ = false;

  Moments moments_{};
  protocol::PoseSample<S> pose_{};
  bool invalid_measurement_ = false;
  std::uint64_t last_measurement_us_ = 0;
  std::uint64_t watchdog_start_us_ = 0;
  bool grace_pending_ = false;          // enabled in this step: the grace restarts at the next one
  bool measured_since_enable_ = false;  // the first measurement's grace is over

  hal::JointState joints_{};
  Twist<S> velocity_ = Twist<S>::Zero();
  FeatureVector<S> error_ = FeatureVector<S>::Zero();
  S error_norm_ = S(0);

  SupervisorState published_state_ = SupervisorState::idle;
  protocol::FaultCode published_fault_ = protocol::FaultCode::none;
  std::uint64_t next_heartbeat_us_ = 0;
  std::uint64_t next_joint_velocity_us_ = 0;
  std::uint64_t next_joint_position_us_ = 0;
  std::uint64_t next_counters_us_ = 0;
  std::uint8_t velocity_counter_ = 0;
  std::uint8_t joint_position_counter_ = 0;
  std::uint8_t joint_velocity_counter_ = 0;
  std::uint8_t heartbeat_counter_ = 0;
  std::uint8_t counters_counter_ = 0;
  std::uint8_t announce_counter_ = 0;
  std::uint64_t next_announce_us_ = 0;
  std::uint32_t announced_nonce_ = 0;
  std::uint32_t announce_freshness_ = 0;  // the handshake answers' own freshness in this session
  std::uint32_t velocity_freshness_ = 0;  // of the next CameraVelocity sample in this session
  std::uint32_t join_nonce_ = 0;          // of the last ArmJoinRequest, answered at the next publish
  bool join_pending_ = false;
  std::uint8_t join_announce_counter_ = 0;
  bool announce_pending_ = false;
  bool emergency_stopped_ = false;           // since the last clear fault: the arm's stop called once
  std::uint32_t unsent_velocity_steps_ = 0;  // consecutive steps whose CameraVelocity did not go out
  bool stopping_ = false;                    // motion not allowed since stopped_since_us_
  bool standstill_violated_ = false;         // in this stop, the arm was still moving after its stopping time
  std::uint64_t stopped_since_us_ = 0;
};

}  // namespace vservo::app
