// The Linux kernel's random numbers (getrandom(2), the same pool as /dev/urandom): what the linux
// port's controller draws its session values from.
#pragma once

#include <cstdint>

#include "vservo/hal/random_source.hpp"

namespace vservo::hal {

class SystemRandomSource final : public RandomSource {
 public:
  // Throws std::system_error when the kernel gives no random bytes (never, on Linux ≥ 3.17 once
  // the pool is initialised).
  std::uint32_t random_u32() override;
};

}  // namespace vservo::hal
