// ARM semihosting (ARM IHI 0130, "Semihosting for AArch32 and AArch64"): the debugger — here
// QEMU with -semihosting — services requests the program signals with BKPT 0xAB (Thumb), the
// operation in r0 and its parameter in r1. The target tests and the image print through it and
// report their exit status to CTest with SYS_EXIT_EXTENDED.
#pragma once

#include <cstdint>

namespace vservo::port {

// Writes a NUL-terminated string to the host's console (SYS_WRITE0).
void semihost_write(const char* text);
// Writes one character (SYS_WRITEC).
void semihost_put(char c);
// The host's time since the program started, in nanoseconds (SYS_ELAPSED over SYS_TICKFREQ):
// under QEMU the host's monotonic clock, whatever the emulated timers do — the tests' reference.
std::uint64_t semihost_elapsed_ns();
// Ends the program; QEMU exits with `status` (SYS_EXIT_EXTENDED, ADP_Stopped_ApplicationExit).
[[noreturn]] void semihost_exit(int status);

}  // namespace vservo::port
