// Whether a computation saturated, for any scalar: in fixed point a saturation stands for the NaN
// or infinity floating point would give (fixed_point.hpp, "saturation as the NaN"), counted in a
// global counter that only the caller of a whole step clears. A part of the step (one candidate's
// SVD, one pseudo-inverse) is judged by the counter's change across it. A floating-point S has no
// counter: never saturated (its non-finite results say so themselves).
#pragma once

#include <cstdint>
#include <limits>

#include "vservo/fixed/fixed_point.hpp"

namespace vservo {

// The fixed-point saturation counter, or 0 for a floating-point S.
template <typename S>
std::uint32_t saturations_so_far() {
  if constexpr (std::numeric_limits<S>::is_exact) {
    return fixed::saturation_count();
  } else {
    return 0;
  }
}

// Whether a saturation was counted since `before` (a saturations_so_far reading); at the
// counter's ceiling a new one would not show, so then every computation counts as saturated.
template <typename S>
bool saturated_since(std::uint32_t before) {
  return saturations_so_far<S>() != before || before == std::numeric_limits<std::uint32_t>::max();
}

}  // namespace vservo
