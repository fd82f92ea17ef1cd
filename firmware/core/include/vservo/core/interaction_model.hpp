// Which interaction matrix L̂ the control law inverts (paper eq. 1; Chaumette & Hutchinson,
// "Visual servo control, Part I", 2006). L at the desired pose is constant and gives a straight
// feature-space decrease near the goal; the current L follows the motion; their mean usually
// gives the best 3D trajectory.
#pragma once

#include <cstdint>

#include "vservo/core/feature_set.hpp"

namespace vservo {

enum class InteractionModel : std::uint8_t { desired, current, mean };

constexpr const char* to_string(InteractionModel model) {
  switch (model) {
    case InteractionModel::desired: return "desired";
    case InteractionModel::current: return "current";
    case InteractionModel::mean: return "mean";
  }
  return "unknown";
}

template <typename S>
InteractionMatrix<S> select_interaction(InteractionModel model, const InteractionMatrix<S>& at_desired,
                                        const InteractionMatrix<S>& at_current) {
  switch (model) {
    case InteractionModel::desired: return at_desired;
    case InteractionModel::current: return at_current;
    case InteractionModel::mean: return S(0.5) * (at_desired + at_current);
  }
  return at_desired;
}

}  // namespace vservo
