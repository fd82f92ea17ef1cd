// The SysTick clock never goes back. Its 64-bit time is the handler's millisecond count and the
// 24-bit counter's fraction of the current millisecond; between the counter's reload and the
// handler's entry (a few instructions) the counter has started a new millisecond that the count
// does not show yet, and under QEMU the handler runs at once but the counter reads 0 for a tick
// after it. A reading taken in either must still be later than the one before it, or a control
// step timed across it comes out a millisecond negative (an unsigned 2^64 − 10^6).
#include <catch2/catch.hpp>

#include <cstdint>

#include "vservo/port/mps2_board.hpp"
#include "vservo/port/systick_clock.hpp"

using namespace vservo;

TEST_CASE("systick_ticks_never_decrease_across_millisecond_wraps") {
  const port::SysTickClock clock(port::kCoreHz);
  constexpr std::uint64_t kSpan = 200u * (port::kCoreHz / 1000u);  // 200 ms: 200 reloads
  const std::uint64_t start = clock.ticks();
  std::uint64_t previous = start;
  std::uint64_t backwards = 0;
  while (previous - start < kSpan) {
    const std::uint64_t now = clock.ticks();
    if (now < previous) ++backwards;
    previous = now < previous ? previous : now;
  }
  CHECK(backwards == 0u);
}

TEST_CASE("systick_microseconds_never_decrease_across_millisecond_wraps") {
  port::SysTickClock clock(port::kCoreHz);
  const hal::Clock& as_hal = clock;
  const std::uint64_t start = as_hal.now_us();
  std::uint64_t previous = start;
  std::uint64_t backwards = 0;
  while (previous - start < 200000u) {
    const std::uint64_t now = as_hal.now_us();
    if (now < previous) ++backwards;
    previous = now < previous ? previous : now;
  }
  CHECK(backwards == 0u);
}

// With the handler held off (interrupts masked, as a higher-priority handler would), a reload
// leaves the millisecond uncounted: the clock must read it from the pending exception.
TEST_CASE("systick_ticks_count_a_millisecond_whose_handler_is_held_off") {
  const port::SysTickClock clock(port::kCoreHz);
  constexpr std::uint64_t kPeriod = port::kCoreHz / 1000u;
  while (clock.ticks() % kPeriod < kPeriod / 2) {  // start half way through a millisecond
  }
  const std::uint64_t start = clock.ticks();
  std::uint64_t previous = start;
  std::uint64_t backwards = 0;
  __asm__ volatile("cpsid i" ::: "memory");
  while (previous - start < kPeriod * 9u / 10u) {
    const std::uint64_t now = clock.ticks();
    if (now < previous) {
      ++backwards;
      break;
    }
    previous = now;
  }
  __asm__ volatile("cpsie i" ::: "memory");
  CHECK(backwards == 0u);
  CHECK(previous / kPeriod == start / kPeriod + 1u);  // the span did cross a millisecond
}
