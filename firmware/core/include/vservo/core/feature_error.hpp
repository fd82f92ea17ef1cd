// The task error e = s − s*, with the α component wrapped to the shortest turn: into (−π, π] for
// oriented α (defined mod 2π), into (−π/2, π/2] for the principal axis (defined mod π).
#pragma once

#include "vservo/core/feature_set.hpp"
#include "vservo/core/orientation.hpp"

namespace vservo {

template <typename S>
FeatureVector<S> feature_error(const FeatureVector<S>& s, const FeatureVector<S>& desired, AlphaMode alpha) {
  FeatureVector<S> e = s - desired;
  const S period = alpha == AlphaMode::oriented ? S(2) * kPi<S> : kPi<S>;
  e(kAlpha) = wrap_angle(e(kAlpha), period);
  return e;
}

}  // namespace vservo
