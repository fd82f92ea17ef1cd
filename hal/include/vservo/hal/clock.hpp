// Monotonic time for the control loop: now, and wait until a deadline. Microseconds on a 64-bit
// counter never wrap in the life of an arm (585 000 years).
#pragma once

#include <cstdint>

namespace vservo::hal {

class Clock {
 public:
  virtual ~Clock() = default;
  std::uint64_t now_us() const { return do_now_us(); }
  // Returns at or after `deadline_us` (at once if it has passed).
  void wait_until(std::uint64_t deadline_us) { do_wait_until(deadline_us); }

 private:
  virtual std::uint64_t do_now_us() const = 0;
  virtual void do_wait_until(std::uint64_t deadline_us) = 0;
};

}  // namespace vservo::hal
