// hal::Clock on the ARMv7-M SysTick timer (ARM DDI 0403, B3.3): a 24-bit down-counter on the core
// clock that interrupts every millisecond; the handler counts milliseconds and now_us() adds the
// fraction elapsed in the current one. One instance per image (it owns the SysTick exception).
#pragma once

#include <cstdint>

#include "vservo/hal/clock.hpp"

extern "C" void vservo_systick_handler();

namespace vservo::port {

class SysTickClock final : public hal::Clock {
 public:
  // core_hz: the clock SysTick counts (the core clock, CLKSOURCE = 1); QEMU's MPS2 boards run
  // SysTick at 25 MHz. Starts the timer.
  explicit SysTickClock(std::uint32_t core_hz);

  // Raw SysTick ticks since start (core clock cycles at the resolution of one tick), for
  // benchmarks: under QEMU -icount shift=0 one tick is 1e9 / core_hz instructions.
  std::uint64_t ticks() const;

 private:
  std::uint64_t do_now_us() const override;
  void do_wait_until(std::uint64_t deadline_us) override;

  std::uint32_t reload_;
};

}  // namespace vservo::port
