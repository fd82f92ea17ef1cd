// VSERVO_KERNEL marks a small loop kernel of the fixed-point scalar (a Jet product, a rotation of
// two columns, a dot product) whose every call is inlined into it ([[gnu::flatten]]). At -Os the fixed-point scalar's
// operators are calls, each costing more than its arithmetic (fixed_point.hpp); inside a kernel
// they are inlined into one loop body, once, so the flash cost is a loop's and not a function's
// worth of unrolled calls (docs/benchmarks.md, "The fixed-point moment servo on the Cortex-M3").
// Inlining changes no result: the kernel runs the same operations on the same operands.
#pragma once

#define VSERVO_KERNEL [[gnu::flatten]]

namespace vservo {

// Whether a kernel may unroll its sums of products into straight-line code. Not on ARMv6-M (the
// Cortex-M0+): without a 32 × 32 → 64-bit multiply each product is a library call, so unrolling
// saves little time for much flash. Either form computes the same exact sums (product_sum.hpp).
#if defined(__ARM_ARCH_6M__)
inline constexpr bool kUnrolledKernels = false;
#else
inline constexpr bool kUnrolledKernels = true;
#endif

}  // namespace vservo
