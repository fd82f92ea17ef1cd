// The fixed-point format of the controller for cores without an FPU (docs/math.md, "The controller
// in fixed point"): Q11.20, range ±2048 and step 9.5e-7.
#pragma once

#include "vservo/fixed/fixed_point.hpp"

namespace vservo::app {

using FixedScalar = fixed::Fixed<20>;

}  // namespace vservo::app
