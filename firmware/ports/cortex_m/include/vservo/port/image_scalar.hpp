// The scalar the controller image computes in, by the core it is built for: float on a core with
// a floating-point unit (__ARM_FP: the M4F's single precision, the M7's), the fixed-point format
// on one without (the M3, where software float costs about ten times the M4F's instructions a
// step: docs/benchmarks.md, docs/math.md "The controller in fixed point").
#pragma once

#include "vservo/app/controller_scalar.hpp"

namespace vservo::port {

#if defined(__ARM_FP)
using ImageScalar = float;
#else
using ImageScalar = app::FixedScalar;
#endif

}  // namespace vservo::port
