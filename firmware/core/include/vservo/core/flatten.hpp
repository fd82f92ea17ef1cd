// VSERVO_FLATTEN: inline every call made inside a function into it ([[gnu::flatten]]), on the
// Cortex-M3 only. There the fixed-point step, built at -Os, otherwise calls out of line for each
// scalar operation and each Eigen coefficient (docs/benchmarks.md, "The fixed-point moment servo
// on the Cortex-M3": the profile before and after). Everywhere else it would only multiply the compile time
// of every file that instantiates the core (minutes each, for every scalar), for a speed no test or
// benchmark measures, so it is empty there.
#pragma once

#if defined(__ARM_ARCH_7M__)
#define VSERVO_FLATTEN [[gnu::flatten]]
#else
#define VSERVO_FLATTEN
#endif
