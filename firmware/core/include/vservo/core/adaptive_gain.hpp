// Gain λ of the control law as a function of the error size (ViSP's vpAdaptiveGain form):
//
//   λ(x) = (λ0 − λ∞) exp(−x λ'0 / (λ0 − λ∞)) + λ∞,     x = ‖s − s*‖∞
//
// so λ(0) = λ0 near convergence (fast final approach), λ(∞) = λ∞ for large errors (no violent
// start), and −λ'0 is the slope at x = 0. λ0 = λ∞ gives a constant gain.
#pragma once

#include <cmath>

namespace vservo {

template <typename S>
struct AdaptiveGain {
  S at_zero = S(0.5);      // λ0
  S at_infinity = S(0.5);  // λ∞
  S slope_at_zero = S(0);  // λ'0, >= 0

  static constexpr AdaptiveGain constant(S lambda) { return {lambda, lambda, S(0)}; }

  S value(S error_norm) const {
    using std::exp;
    const S span = at_zero - at_infinity;
    if (span == S(0)) return at_infinity;
    return span * exp(-error_norm * slope_at_zero / span) + at_infinity;
  }

  bool valid() const {
    using std::isfinite;
    return isfinite(at_zero) && isfinite(at_infinity) && isfinite(slope_at_zero) && at_zero > S(0) &&
           at_infinity > S(0) && slope_at_zero >= S(0);
  }
};

}  // namespace vservo
