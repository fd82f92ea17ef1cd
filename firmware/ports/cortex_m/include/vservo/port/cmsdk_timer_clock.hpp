// hal::Clock on a CMSDK APB timer (ARM DDI 0479, "APB timer") left free-running: a 32-bit
// down-counter at the peripheral clock that reloads 0xFFFFFFFF when it reaches 0, its interrupt
// off. The time is the distance the counter has travelled, extended past its wraps (every 2^32
// ticks: 171.8 s at 25 MHz) by the readings themselves, so it needs a reading every wrap period:
// the control loop reads it every period (at most 1 s).
//
// No interrupt counts time here, so a handler held off loses none: interrupts masked, or under
// QEMU the host not running the emulator for a while. SysTick's millisecond count loses every
// reload but one while its handler waits (measured: an image at 20 ms made 46 steps a second on
// a loaded host instead of 50). Sleeping between steps is still SysTick's: its millisecond
// interrupt wakes the core (WFI) to look at the time.
//
// One instance per timer. Read it from one context only (the main loop): the extension of the
// count is a read-modify-write.
#pragma once

#include <cstdint>

#include "vservo/hal/clock.hpp"
#include "vservo/port/systick_clock.hpp"

namespace vservo::port {

class CmsdkTimerClock final : public hal::Clock {
 public:
  // base: the timer's registers; timer_hz: its clock; core_hz: SysTick's, for the wake-ups.
  // start_value: the counter's first value (a test starts it just before a wrap). Starts both.
  CmsdkTimerClock(std::uintptr_t base, std::uint32_t timer_hz, std::uint32_t core_hz,
                  std::uint32_t start_value = 0xFFFFFFFFu);

  // Timer ticks since the start.
  std::uint64_t ticks() const;

 private:
  std::uint64_t do_now_us() const override;
  void do_wait_until(std::uint64_t deadline_us) override;

  SysTickClock wakeups_;
  std::uintptr_t base_;
  std::uint32_t timer_hz_;
  mutable std::uint32_t last_value_;
  mutable std::uint64_t elapsed_ = 0;
};

}  // namespace vservo::port
