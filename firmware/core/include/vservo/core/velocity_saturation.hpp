// Velocity limits that keep the direction of the commanded twist: when any component exceeds its
// limit, the whole vector is scaled down by the same factor (as ViSP's simulated robots do), so the
// camera still moves along the direction the control law chose. The defaults let the camera reach
// the paper's §3 positioning speeds (peaks of 23 cm/s and 85°/s); ViSP's simulators use 0.2 m/s and
// 0.7 rad/s (40°/s), which the paper's §2 runs keep (scenarios/*.yaml).
#pragma once

#include <cmath>

#include "vservo/common/se3.hpp"

namespace vservo {

template <typename S>
struct VelocityLimits {
  S max_translation = S(0.3);  // m/s, per component
  S max_rotation = S(1.6);     // rad/s, per component (92°/s)

  bool valid() const {
    using std::isfinite;
    return isfinite(max_translation) && isfinite(max_rotation) && max_translation > S(0) && max_rotation > S(0);
  }
};

template <typename S>
struct SaturatedTwist {
  Twist<S> velocity;
  S scale = S(1);  // the factor applied, 1 when nothing was limited
};

template <typename S>
SaturatedTwist<S> saturate_velocity(const Twist<S>& v, const VelocityLimits<S>& limits) {
  const S translation_peak = v.template head<3>().cwiseAbs().maxCoeff();
  const S rotation_peak = v.template tail<3>().cwiseAbs().maxCoeff();
  S scale = S(1);
  if (translation_peak > limits.max_translation) scale = limits.max_translation / translation_peak;
  if (rotation_peak * scale > limits.max_rotation) scale = limits.max_rotation / rotation_peak;
  return {v * scale, scale};
}

}  // namespace vservo
