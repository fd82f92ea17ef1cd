#include "vservo/host/fast_point_moments.hpp"

#include "vservo/common/point_moments.hpp"

namespace vservo {

// flatten: the template and its lambdas are inlined into each clone, so that all of them are
// compiled for the clone's instruction set (a call out would run the baseline code).
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define VSERVO_MULTIVERSION __attribute__((target_clones("arch=x86-64-v3", "default"), flatten))
#else
#define VSERVO_MULTIVERSION
#endif

VSERVO_MULTIVERSION MomentSet<double> fast_point_moments(const double* x, const double* y, std::size_t count) {
  return point_moments(x, y, count);
}

// Float stays on the portable build: its x86-64-v3 clone measured twice as slow (vs-bench), the
// four-lane blocks filling only half an AVX register.
MomentSet<float> fast_point_moments(const float* x, const float* y, std::size_t count) {
  return point_moments(x, y, count);
}

}  // namespace vservo
