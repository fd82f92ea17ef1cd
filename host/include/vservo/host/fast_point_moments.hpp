// The core's discrete-moment accumulation (common/point_moments.hpp), compiled twice on x86-64 —
// for the baseline instruction set and for x86-64-v3 (AVX2 + FMA) — with the loader picking the
// best one this CPU runs (GCC function multiversioning). Same arithmetic, same results to
// rounding; 1.6× faster where AVX2 exists (double; float keeps the portable build, which is
// faster for it). Other architectures get the portable build only.
#pragma once

#include <cstddef>

#include "vservo/common/moment_set.hpp"

namespace vservo {

MomentSet<double> fast_point_moments(const double* x, const double* y, std::size_t count);
MomentSet<float> fast_point_moments(const float* x, const float* y, std::size_t count);

}  // namespace vservo
