// CLOCK_MONOTONIC, with absolute-deadline sleeps (clock_nanosleep TIMER_ABSTIME) so that a periodic
// loop does not drift by its own execution time.
#pragma once

#include <cerrno>
#include <cstdint>
#include <ctime>

#include "vservo/hal/clock.hpp"

namespace vservo::hal {

class PosixClock final : public Clock {
 private:
  std::uint64_t do_now_us() const override {
    timespec ts{};
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return static_cast<std::uint64_t>(ts.tv_sec) * 1000000U + static_cast<std::uint64_t>(ts.tv_nsec) / 1000U;
  }
  void do_wait_until(std::uint64_t deadline_us) override {
    timespec ts{};
    ts.tv_sec = static_cast<time_t>(deadline_us / 1000000U);
    ts.tv_nsec = static_cast<long>((deadline_us % 1000000U) * 1000U);
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
    }
  }
};

}  // namespace vservo::hal
