// A clock that only moves when told: waiting until a deadline jumps there. Lockstep simulation and
// unit tests run on it, so no test depends on wall time (STYLE.md, injected clocks).
#pragma once

#include <cstdint>

#include "vservo/hal/clock.hpp"

namespace vservo::hal {

class SimulatedClock final : public Clock {
 public:
  explicit SimulatedClock(std::uint64_t start_us = 0) : now_(start_us) {}
  void advance(std::uint64_t us) { now_ += us; }
  void set(std::uint64_t us) { now_ = us; }

 private:
  std::uint64_t do_now_us() const override { return now_; }
  void do_wait_until(std::uint64_t deadline_us) override {
    if (deadline_us > now_) now_ = deadline_us;
  }
  std::uint64_t now_;
};

}  // namespace vservo::hal
