// VSERVO_FLATTEN: inline every call made inside a function into it ([[gnu::flatten]]), where a
// build asks for it (VSERVO_FLATTEN_CORE defined). It took the Cortex-M3's fixed-point step from
// 399 k to the figures in docs/benchmarks.md ("The fixed-point moment servo on the Cortex-M3"), but
// it also made the M3 controller image 568 KiB of flash against its 96 KiB budget, and multiplied
// the compile time of every file that instantiates the core; so no build defines it today.
#pragma once

#if defined(VSERVO_FLATTEN_CORE)
#define VSERVO_FLATTEN [[gnu::flatten]]
#else
#define VSERVO_FLATTEN
#endif
