#include "vservo/port/cmsdk_timer_clock.hpp"

#include "vservo/port/fault.hpp"

namespace vservo::port {
namespace {

// CMSDK APB timer registers (ARM DDI 0479, "APB timer").
struct ApbTimer {
  volatile std::uint32_t ctrl;    // ENABLE 0, EXTIN as enable 1, EXTIN as clock 2, INTERRUPT ENABLE 3
  volatile std::uint32_t value;   // the counter
  volatile std::uint32_t reload;  // loaded into the counter when it reaches 0
  volatile std::uint32_t intstatus_intclear;
};
ApbTimer& timer_at(std::uintptr_t base) { return *reinterpret_cast<ApbTimer*>(base); }

constexpr std::uint32_t kEnable = 1u << 0;
constexpr std::uint32_t kFullRange = 0xFFFFFFFFu;

}  // namespace

CmsdkTimerClock::CmsdkTimerClock(std::uintptr_t base, std::uint32_t timer_hz, std::uint32_t core_hz,
                                 std::uint32_t start_value)
    : wakeups_(core_hz), base_(base), timer_hz_(timer_hz), last_value_(start_value) {
  if (timer_hz < 1000000u) fatal("CmsdkTimerClock: a timer under 1 MHz cannot give microseconds");
  ApbTimer& timer = timer_at(base_);
  timer.ctrl = 0;
  timer.reload = kFullRange;  // a period of 2^32 ticks: the wrap is a modular step of the count
  timer.value = start_value;
  timer.intstatus_intclear = 1u;
  timer.ctrl = kEnable;
}

std::uint64_t CmsdkTimerClock::ticks() const {
  const std::uint32_t value = timer_at(base_).value;
  // A down-counter: the ticks since the last reading, modulo 2^32 across a wrap.
  elapsed_ += static_cast<std::uint32_t>(last_value_ - value);
  last_value_ = value;
  return elapsed_;
}

// Whole seconds and the rest apart: ticks · 10^6 would overflow 64 bits after 8.5 days at 25 MHz.
std::uint64_t CmsdkTimerClock::do_now_us() const {
  const std::uint64_t t = ticks();
  return t / timer_hz_ * 1000000u + t % timer_hz_ * 1000000u / timer_hz_;
}

void CmsdkTimerClock::do_wait_until(std::uint64_t deadline_us) {
  while (do_now_us() < deadline_us) __asm__ volatile("wfi");  // SysTick's millisecond wakes the core
}

}  // namespace vservo::port
