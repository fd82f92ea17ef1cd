// What the controller application needs to be told: its period, the watchdog, the convergence
// test, the control law's gain and limits, the moment-feature choices, and the arm's joint limits.
// Defaults are those of a 100 Hz loop on a Viper-850-class arm (docs/protocol.md, docs/safety.md);
// the host can change gain, limits and targets at run time over CAN.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "vservo/core/control_law.hpp"
#include "vservo/core/error_rate_estimator.hpp"
#include "vservo/core/moment_servo.hpp"
#include "vservo/hal/arm.hpp"
#include "vservo/protocol/aes128_cmac.hpp"
#include "vservo/protocol/message_catalogue.hpp"

namespace vservo::app {

// What the installation allows, whatever the bus asks: SetGain and SetLimits beyond these are
// refused (docs/safety.md). They live in the controller's configuration, never on the bus.
template <typename S>
struct InstallationLimits {
  S max_gain = S(20);            // 1/s, for λ(0) and λ(∞) (the §3 scenarios run λ(0) = 15)
  S max_linear_speed = S(0.5);   // m/s
  S max_angular_speed = S(2.0);  // rad/s

  bool valid() const { return max_gain > S(0) && max_linear_speed > S(0) && max_angular_speed > S(0); }
  bool allow(const AdaptiveGain<S>& gain) const { return gain.at_zero <= max_gain && gain.at_infinity <= max_gain; }
  bool allow(const VelocityLimits<S>& limits) const {
    return limits.max_translation <= max_linear_speed && limits.max_rotation <= max_angular_speed;
  }
};

// The control periods a controller runs at, 1 ms … 1 s (the linux port's --period-ms, the Cortex-M
// image's .control_period section): beyond a second the watchdog's W + ½ periods leave a stopped
// tracker unnoticed for seconds.
inline constexpr std::uint32_t kMinPeriodUs = 1000U;
inline constexpr std::uint32_t kMaxPeriodUs = 1000000U;

template <typename S>
struct ControllerConfig {
  // The bus key of the installation (docs/protocol.md, "Authentication"): from a key file on a
  // PC, from its flash section on a board. The zero key is no key: such a configuration is invalid.
  protocol::AesKey key{};
  InstallationLimits<S> installation{};

  std::uint32_t period_us = 1000U * protocol::kControlPeriodMs;
  std::uint8_t watchdog_periods = 3;       // a measurement older than this many periods is a fault
  // The first measurement after an enable is due within this (or W + ½ periods, if longer): the
  // host images once it sees the controller servoing; the arm does not move until it comes.
  std::uint32_t first_measurement_grace_us = 500000;
  std::uint8_t max_counter_delta = 2;      // E2E: samples that may be lost between two accepted ones
  std::uint16_t max_frames_per_step = 64;  // bounded work: frames drained per step at most
  bool install_filters = true;             // CAN acceptance filters for the identifiers listened to

  S desired_depth = S(0.5);             // Z* (SetTarget.DesiredDepth)
  S convergence_threshold = S(1e-4);    // ‖s − s*‖ (SetTarget.ConvergenceThreshold)
  std::uint8_t convergence_steps = 10;  // (SetTarget.ConvergenceSteps)
  S min_inlier_ratio = S(0.3);          // pose servo: a worse pose is an invalid measurement

  ControlLawConfig<S> law{};
  MomentServoSettings moments{};
  // Pose servo: compensate the object's own motion, v = −L⁺ (λ e + ê_t) (SelectMode.FeedForward).
  bool feed_forward = false;
  ErrorRateSettings<S> error_rate{};

  hal::JointVector joint_lower = hal::JointVector::Constant(-6.3F);     // rad
  hal::JointVector joint_upper = hal::JointVector::Constant(6.3F);      // rad
  hal::JointVector max_joint_speed = hal::JointVector::Constant(3.0F);  // rad/s
  // A stopped arm is at standstill when no joint moves faster than this: a latched fault is cleared
  // only then (docs/safety.md).
  float standstill_joint_speed = 0.01F;  // rad/s
  // Standstill monitoring (docs/safety.md): once motion is no longer allowed, the arm must be at
  // standstill within its stopping time; an arm still moving then is stopped by its emergency stop
  // (category 0) and the fault is an arm fault.
  std::uint32_t standstill_timeout_us = 500000;

  std::uint32_t heartbeat_period_us = 50000;
  // JointPosition at most this often (docs/protocol.md, "Bus load"); 0: every step, as lockstep
  // needs (it answers the tracker's image).
  std::uint32_t joint_position_period_us = 1000U * protocol::kJointTelemetryPeriodMs;
  std::uint32_t joint_velocity_period_us = 100000;
  std::uint32_t counters_period_us = 1000000;

  bool has_key() const {
    return std::any_of(key.begin(), key.end(), [](std::uint8_t b) { return b != 0; });
  }

  bool valid() const {
    using std::isfinite;
    return has_key() && installation.valid() && installation.allow(law.gain) && installation.allow(law.limits) &&
           standstill_joint_speed > 0.0F && standstill_timeout_us > 0 && period_us >= kMinPeriodUs && period_us <= kMaxPeriodUs && watchdog_periods > 0 && max_frames_per_step > 0 &&
           isfinite(desired_depth) && desired_depth > S(0) && isfinite(convergence_threshold) &&
           convergence_threshold >= S(0) && convergence_steps > 0 && law.gain.valid() && law.limits.valid() &&
           law.max_condition_number >= S(1) && error_rate.valid() &&
           (joint_lower.array() < joint_upper.array()).all() && (max_joint_speed.array() > 0.0F).all();
  }
};

}  // namespace vservo::app
