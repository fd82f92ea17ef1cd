// A controller configuration in another scalar: the one a PC or a configuration file gives
// (double) as a fixed-point controller keeps it, converted once when the controller is built.
// Every scalar is rounded to the nearest value of the target format (a fixed-point conversion
// saturates, and counts it, beyond its range); the integer and float fields are copied.
#pragma once

#include "vservo/app/controller_config.hpp"

namespace vservo::app {

template <typename T, typename U>
AdaptiveGain<T> scalar_cast(const AdaptiveGain<U>& g) {
  return {static_cast<T>(g.at_zero), static_cast<T>(g.at_infinity), static_cast<T>(g.slope_at_zero)};
}

template <typename T, typename U>
VelocityLimits<T> scalar_cast(const VelocityLimits<U>& l) {
  return {static_cast<T>(l.max_translation), static_cast<T>(l.max_rotation)};
}

template <typename T, typename U>
ControlLawConfig<T> scalar_cast(const ControlLawConfig<U>& c) {
  ControlLawConfig<T> out;
  out.gain = scalar_cast<T>(c.gain);
  out.limits = scalar_cast<T>(c.limits);
  out.max_condition_number = static_cast<T>(c.max_condition_number);
  return out;
}

template <typename T, typename U>
ErrorRateSettings<T> scalar_cast(const ErrorRateSettings<U>& e) {
  ErrorRateSettings<T> out;
  out.time_constant = static_cast<T>(e.time_constant);
  out.max_rate = static_cast<T>(e.max_rate);
  return out;
}

template <typename T, typename U>
InstallationLimits<T> scalar_cast(const InstallationLimits<U>& i) {
  return {static_cast<T>(i.max_gain), static_cast<T>(i.max_linear_speed), static_cast<T>(i.max_angular_speed)};
}

template <typename T, typename U>
ControllerConfig<T> scalar_cast(const ControllerConfig<U>& c) {
  ControllerConfig<T> out;
  out.key = c.key;
  out.installation = scalar_cast<T>(c.installation);
  out.period_us = c.period_us;
  out.watchdog_periods = c.watchdog_periods;
  out.first_measurement_grace_us = c.first_measurement_grace_us;
  out.max_counter_delta = c.max_counter_delta;
  out.max_frames_per_step = c.max_frames_per_step;
  out.install_filters = c.install_filters;
  out.desired_depth = static_cast<T>(c.desired_depth);
  out.convergence_threshold = static_cast<T>(c.convergence_threshold);
  out.convergence_steps = c.convergence_steps;
  out.min_inlier_ratio = static_cast<T>(c.min_inlier_ratio);
  out.law = scalar_cast<T>(c.law);
  out.moments = c.moments;
  out.feed_forward = c.feed_forward;
  out.error_rate = scalar_cast<T>(c.error_rate);
  out.joint_lower = c.joint_lower;
  out.joint_upper = c.joint_upper;
  out.max_joint_speed = c.max_joint_speed;
  out.standstill_joint_speed = c.standstill_joint_speed;
  out.standstill_timeout_us = c.standstill_timeout_us;
  out.heartbeat_period_us = c.heartbeat_period_us;
  out.joint_position_period_us = c.joint_position_period_us;
  out.joint_velocity_period_us = c.joint_velocity_period_us;
  out.counters_period_us = c.counters_period_us;
  return out;
}

}  // namespace vservo::app
