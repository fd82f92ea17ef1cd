#include "vservo/port/systick_clock.hpp"

#include "vservo/port/fault.hpp"

namespace vservo::port {
namespace {

// SysTick registers (ARM DDI 0403, B3.3.2).
struct SysTick {
  volatile std::uint32_t csr;  // control and status: ENABLE 0, TICKINT 1, CLKSOURCE 2, COUNTFLAG 16
  volatile std::uint32_t rvr;  // reload value (24 bits)
  volatile std::uint32_t cvr;  // current value; any write clears it
  volatile std::uint32_t calib;
};
SysTick& systick() { return *reinterpret_cast<SysTick*>(0xE000E010u); }

// Interrupt Control and State Register (ARM DDI 0403, B3.2.4): PENDSTSET reads 1 while a SysTick
// exception is pending, i.e. the counter has reloaded and the handler has not counted it yet.
volatile std::uint32_t& icsr() { return *reinterpret_cast<volatile std::uint32_t*>(0xE000ED04u); }
constexpr std::uint32_t kPendSysTick = 1u << 26;

constexpr std::uint32_t kEnable = 1u << 0, kTickInt = 1u << 1, kCoreClock = 1u << 2;
constexpr std::uint32_t kMaxReload = 0x00FFFFFFu;

// Milliseconds since start, written only by the SysTick handler.
volatile std::uint32_t g_milliseconds = 0;

}  // namespace

SysTickClock::SysTickClock(std::uint32_t core_hz) : reload_(core_hz / 1000u - 1u) {
  if (core_hz < 1000u || reload_ > kMaxReload) fatal("SysTickClock: core_hz gives no 24-bit 1 ms reload");
  systick().csr = 0;
  systick().rvr = reload_;
  systick().cvr = 0;
  systick().csr = kEnable | kTickInt | kCoreClock;
}

// A millisecond ends where the counter steps from 1 to 0: that step pends the SysTick exception,
// whose handler counts it. So within a millisecond the counter reads 0 (its first tick), then the
// reload value down to 1 (its last). The count is read around the counter: if it moved, the
// handler ran in between and the reading is taken again. It does not show a millisecond whose
// handler has not run yet (between the step to 0 and the handler's entry, a few instructions): a
// pending SysTick says so, and the counter read after the pending bit is that next millisecond's
// (the one read before the bit, when none was pending, is still this one's).
std::uint64_t SysTickClock::ticks() const {
  std::uint32_t ms = 0;
  std::uint32_t before = 0;
  std::uint32_t after = 0;
  bool unseen_millisecond = false;
  do {
    ms = g_milliseconds;
    before = systick().cvr;
    unseen_millisecond = (icsr() & kPendSysTick) != 0;
    after = systick().cvr;
  } while (ms != g_milliseconds);
  const std::uint64_t period = reload_ + 1u;
  const auto into_millisecond = [period](std::uint32_t counter) -> std::uint64_t {
    return counter == 0u ? 0u : period - counter;
  };
  if (unseen_millisecond) return (static_cast<std::uint64_t>(ms) + 1u) * period + into_millisecond(after);
  return static_cast<std::uint64_t>(ms) * period + into_millisecond(before);
}

std::uint64_t SysTickClock::do_now_us() const { return ticks() * 1000u / (reload_ + 1u); }

void SysTickClock::do_wait_until(std::uint64_t deadline_us) {
  while (do_now_us() < deadline_us) __asm__ volatile("wfi");  // the SysTick interrupt wakes the core
}

}  // namespace vservo::port

void vservo_systick_handler() { vservo::port::g_milliseconds = vservo::port::g_milliseconds + 1u; }
