// The estimate ê_t of ∂e/∂t, the part of the error's rate that the camera's own motion does not
// explain (a moving object), for the feed-forward of the control law (control_law.hpp):
//
//   ė = L v + ∂e/∂t                                      (Chaumette & Hutchinson, IEEE RAM 13(4),
//   v = −L̂⁺ (λ e + ê_t)                                   2006, "target tracking")
//
// ê_t is the measured rate of e minus the rate the camera's last command caused, low-pass filtered:
//
//   ê_t,k = (1 − β) ê_t,k−1 + β [ (e_k − e_k−1)/Δt − L_k−1 v_k−1 ],   β = Δt / (τ + Δt)
//
// v_k−1 is the velocity actually commanded at the previous step (after saturation) and L_k−1 the
// interaction matrix it was computed with: in lockstep the measurement e_k is taken after v_k−1
// acted for one period, so the bracket is exact for a constant L and ∂e/∂t. β is the discrete
// first-order low-pass of time constant τ (a rate-independent choice: β = 0.091 at 100 Hz, 0.167 at
// 50 Hz for the default τ = 0.1 s). τ trades noise for lag: the backward difference turns a pose
// noise σ into σ√2/Δt, which the filter reduces to about β σ √(2/(2 − β)) / Δt; and a changing
// ∂e/∂t is followed τ + Δt/2 late, which leaves a tracking error ≈ (τ + Δt/2) |∂²e/∂t²| / λ
// instead of the plain law's |∂e/∂t| / λ. τ = 0.1 s is shorter than the loop's own time constant
// 1/λ (0.5 … 1 s at the default gains), so the estimate settles before the feedback does
// (docs/math.md, "Motion compensation").
//
// The estimate is bounded component-wise by max_rate (the whole vector scaled, as the velocity
// saturation does), and everything is refused without a change when an input is not finite. The
// caller restarts it (reset) whenever the one-period relation between two measurements breaks: on
// enable, mode change, fault, or a missing measurement.
#pragma once

#include <cmath>
#include <cstdint>

#include "vservo/common/se3.hpp"
#include "vservo/core/feature_set.hpp"

namespace vservo {

template <typename S>
struct ErrorRateSettings {
  S time_constant = S(0.1);  // τ, seconds
  // Per component of ê_t, 1/s (x, y normalised, log(Z/Z*), θu in rad): 2/s is an object moving
  // 1 m/s across or along the optical axis at 0.5 m, or turning 115°/s — more than the default
  // velocity limits let the camera follow, so a larger estimate is a measurement fault, not motion.
  S max_rate = S(2);

  bool valid() const {
    using std::isfinite;
    return isfinite(time_constant) && time_constant >= S(0) && isfinite(max_rate) && max_rate > S(0);
  }
};

enum class ErrorRateStatus : std::uint8_t {
  updated,        // the estimate took the new measurement
  clamped,        // updated, and scaled into max_rate
  first_sample,   // no previous measurement (after a reset): remembered, the estimate unchanged
  invalid_input,  // non-finite input, Δt ≤ 0 or invalid settings: nothing changed
};

constexpr const char* to_string(ErrorRateStatus status) {
  switch (status) {
    case ErrorRateStatus::updated: return "updated";
    case ErrorRateStatus::clamped: return "clamped";
    case ErrorRateStatus::first_sample: return "first sample";
    case ErrorRateStatus::invalid_input: return "invalid input";
  }
  return "unknown";
}

template <typename S>
class ErrorRateEstimator {
 public:
  // Takes e_k, measured dt seconds after e_k−1; returns the status, rate() the estimate.
  ErrorRateStatus update(const FeatureVector<S>& error, S dt, const ErrorRateSettings<S>& settings) {
    using std::isfinite;
    if (!error.allFinite() || !(dt > S(0)) || !isfinite(dt) || !settings.valid()) {
      return ErrorRateStatus::invalid_input;
    }
    if (!has_previous_) {
      previous_error_ = error;
      has_previous_ = true;
      return ErrorRateStatus::first_sample;
    }
    const FeatureVector<S> observed = (error - previous_error_) / dt - caused_by_camera_;
    const S beta = dt / (settings.time_constant + dt);
    FeatureVector<S> next = (S(1) - beta) * rate_ + beta * observed;
    if (!next.allFinite()) return ErrorRateStatus::invalid_input;
    const S peak = next.cwiseAbs().maxCoeff();
    ErrorRateStatus status = ErrorRateStatus::updated;
    if (peak > settings.max_rate) {
      next *= settings.max_rate / peak;
      status = ErrorRateStatus::clamped;
    }
    rate_ = next;
    previous_error_ = error;
    caused_by_camera_.setZero();  // until commanded() says what the next period's camera motion is
    return status;
  }

  // The velocity commanded after this measurement and the L it was computed with: their product
  // L v is the rate of e the camera causes until the next measurement. False (nothing changed)
  // when an input is not finite.
  bool commanded(const InteractionMatrix<S>& interaction, const Twist<S>& velocity) {
    if (!interaction.allFinite() || !velocity.allFinite()) return false;
    caused_by_camera_ = interaction * velocity;
    return true;
  }

  void reset() {
    rate_.setZero();
    previous_error_.setZero();
    caused_by_camera_.setZero();
    has_previous_ = false;
  }

  const FeatureVector<S>& rate() const { return rate_; }
  bool has_previous() const { return has_previous_; }

 private:
  FeatureVector<S> rate_ = FeatureVector<S>::Zero();
  FeatureVector<S> previous_error_ = FeatureVector<S>::Zero();
  FeatureVector<S> caused_by_camera_ = FeatureVector<S>::Zero();
  bool has_previous_ = false;
};

}  // namespace vservo
