// The APB timer clock keeps time whatever the interrupts do: its count is the free-running
// counter's distance, extended across the counter's wraps by the readings, never a count of
// interrupts. Its reference here is the host's clock (semihosting's SYS_ELAPSED); SysTick's
// millisecond count, read beside it, shows the time an interrupt-counted clock loses.
#include <catch2/catch.hpp>

#include <cstdint>

#include "vservo/port/cmsdk_timer_clock.hpp"
#include "vservo/port/mps2_board.hpp"
#include "vservo/port/semihosting.hpp"
#include "vservo/port/systick_clock.hpp"

using namespace vservo;

namespace {
constexpr std::uint32_t kTicksPerMs = port::kApbHz / 1000u;

void mask_interrupts() { __asm__ volatile("cpsid i" ::: "memory"); }
void unmask_interrupts() { __asm__ volatile("cpsie i" ::: "memory"); }
}  // namespace

TEST_CASE("apb_timer_clock_never_decreases_across_the_counters_wrap") {
  // The counter 5 ms before it wraps from 0 to 2^32 - 1.
  const port::CmsdkTimerClock clock(port::kTimer1Base, port::kApbHz, port::kCoreHz, 5u * kTicksPerMs);
  const hal::Clock& as_hal = clock;
  std::uint64_t previous = as_hal.now_us();
  std::uint64_t backwards = 0;
  while (previous < 20000u) {
    const std::uint64_t now = as_hal.now_us();
    if (now < previous) ++backwards;
    previous = now < previous ? previous : now;
  }
  CHECK(backwards == 0u);
  CHECK(clock.ticks() >= 20u * kTicksPerMs);  // through the wrap, counted as the 5 ms before it and more
}

// 100 ms with interrupts masked (a long critical section; under QEMU also what a host that does not
// run the emulator for a while looks like): the clock still measures them as the host does, within
// the 20 ms that the host may take between two of its readings on a loaded machine; SysTick's
// count sees one reload of the hundred.
TEST_CASE("apb_timer_clock_keeps_time_while_interrupts_are_masked") {
  const port::CmsdkTimerClock clock(port::kTimer1Base, port::kApbHz, port::kCoreHz);
  const port::SysTickClock systick(port::kCoreHz);
  const hal::Clock& as_hal = clock;
  const std::uint64_t host_start_ns = port::semihost_elapsed_ns();
  const std::uint64_t start_us = as_hal.now_us();
  const std::uint64_t systick_start = systick.ticks();
  mask_interrupts();
  while (as_hal.now_us() - start_us < 100000u) {
  }
  unmask_interrupts();
  const std::uint64_t settle_us = as_hal.now_us();
  while (as_hal.now_us() - settle_us < 2000u) {  // the pending SysTick handler runs
  }
  const std::uint64_t elapsed_us = as_hal.now_us() - start_us;
  const std::uint64_t host_us = (port::semihost_elapsed_ns() - host_start_ns) / 1000u;
  const std::uint64_t systick_ms = (systick.ticks() - systick_start) / kTicksPerMs;
  INFO("clock " << elapsed_us << " us, host " << host_us << " us, SysTick " << systick_ms << " ms");
  REQUIRE(host_us > 0u);  // semihosting answered
  CHECK(elapsed_us >= 102000u);
  CHECK((elapsed_us > host_us ? elapsed_us - host_us : host_us - elapsed_us) <= 20000u);
  CHECK(systick_ms < 10u);
}
