// Reset and the vector table of an ARMv7-M core (ARM DDI 0403, B1.5.2–B1.5.3) or an ARMv6-M one
// (ARM DDI 0419, B1.5.2–B1.5.3): the core loads SP from word 0 and jumps to word 1. The reset handler enables the FPU (before any floating-point
// instruction can run), copies .data from flash, zeroes .bss, runs the static constructors, calls
// main and reports its return value as the exit status (semihosting).
//
// Static constructors are run from the linker script's __init_array_start/__init_array_end rather
// than through newlib's __libc_init_array, which needs crti/crtn's _init/_fini (-nostartfiles
// links neither). Static destructors never run: the image never returns, and the tests exit through
// semihosting (__aeabi_atexit is defined in runtime.cpp accordingly).
#include <cstdint>

#include "vservo/port/fault.hpp"
#include "vservo/port/semihosting.hpp"

extern "C" {
// From mps2.ld.
extern std::uint32_t __data_start[], __data_end[], __data_load[];
extern std::uint32_t __bss_start[], __bss_end[];
extern std::uint32_t __stack_top[];
using Constructor = void (*)();
extern Constructor __init_array_start[], __init_array_end[];

// main under another C++ name: ISO C++ forbids calling ::main, the linker knows only the symbol.
int vservo_main() __asm__("main");
[[noreturn]] void vservo_reset_handler();
void vservo_systick_handler();
void vservo_uart0_rx_handler();
}

namespace {

// CPACR (ARM DDI 0403, B3.2.20): full access to coprocessors 10 and 11, the FPU.
void enable_fpu() {
#if defined(__ARM_FP)
  volatile std::uint32_t& cpacr = *reinterpret_cast<volatile std::uint32_t*>(0xE000ED88u);
  cpacr = cpacr | (0xFu << 20);
  __asm__ volatile("dsb\n\tisb" ::: "memory");
#endif
}

// Word copies through volatile pointers: the compiler may neither call memcpy/memset (whose own
// static data is not initialised yet) nor use FPU registers for them.
void init_memory() {
  volatile std::uint32_t* to = __data_start;
  const volatile std::uint32_t* from = __data_load;
  while (to < __data_end) *to++ = *from++;
  for (volatile std::uint32_t* p = __bss_start; p < __bss_end; ++p) *p = 0;
}

[[noreturn]] void unexpected_exception() { vservo::port::fatal("unexpected exception or interrupt"); }
[[noreturn]] void hard_fault() { vservo::port::fatal("hard fault"); }
// ARMv6-M has neither the configurable faults nor the debug monitor: every fault escalates to
// HardFault, and their vector table words are reserved.
#if !defined(__ARM_ARCH_6M__)
[[noreturn]] void memory_fault() { vservo::port::fatal("memory management fault"); }
[[noreturn]] void bus_fault() { vservo::port::fatal("bus fault"); }
[[noreturn]] void usage_fault() { vservo::port::fatal("usage fault"); }
#endif

using Handler = void (*)();
constexpr int kSystemVectors = 16;
constexpr int kIrqVectors = 32;  // the MPS2 FPGA images wire 32 external interrupts (AN385)

}  // namespace

void vservo_reset_handler() {
  enable_fpu();
  init_memory();
  // The linker script defines both symbols around the one .init_array section, so they bound one
  // array; cppcheck sees two unrelated objects.
  // cppcheck-suppress comparePointers
  for (Constructor* c = __init_array_start; c < __init_array_end; ++c) (*c)();
  vservo::port::semihost_exit(vservo_main());
}

// Word 0 is the initial stack pointer, stored as a handler-sized word (the table is an array of
// 32-bit words whatever their meaning).
__attribute__((section(".vectors"), used)) const Handler vservo_vectors[kSystemVectors + kIrqVectors] = {
    reinterpret_cast<Handler>(__stack_top),
    vservo_reset_handler,
    unexpected_exception,  // NMI
    hard_fault,
#if defined(__ARM_ARCH_6M__)
    nullptr,
    nullptr,
    nullptr,               // reserved
#else
    memory_fault,
    bus_fault,
    usage_fault,
#endif
    nullptr,
    nullptr,
    nullptr,
    nullptr,               // reserved
    unexpected_exception,  // SVCall
#if defined(__ARM_ARCH_6M__)
    nullptr,               // reserved
#else
    unexpected_exception,  // debug monitor
#endif
    nullptr,               // reserved
    unexpected_exception,  // PendSV
    vservo_systick_handler,
    // External interrupts: UART0 receive (IRQ 0); any other that fires is a fault.
    vservo_uart0_rx_handler,
    unexpected_exception,
    unexpected_exception,
    unexpected_exception,
    unexpected_exception,
    unexpected_exception,
    unexpected_exception,
    unexpected_exception,
    unexpected_exception,
    unexpected_exception,
    unexpected_exception,
    unexpected_exception,
    unexpected_exception,
    unexpected_exception,
    unexpected_exception,
    unexpected_exception,
    unexpected_exception,
    unexpected_exception,
    unexpected_exception,
    unexpected_exception,
    unexpected_exception,
    unexpected_exception,
    unexpected_exception,
    unexpected_exception,
    unexpected_exception,
    unexpected_exception,
    unexpected_exception,
    unexpected_exception,
    unexpected_exception,
    unexpected_exception,
    unexpected_exception,
    unexpected_exception,
};
