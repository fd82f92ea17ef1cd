// A reproducible RandomSource for simulations and tests (splitmix64, Steele et al. 2014): the same
// seed gives the same session values, so a lockstep run and its capture replay bit for bit. Never a
// backend for a controller on a real bus: its values are predictable.
#pragma once

#include <cstdint>

#include "vservo/hal/random_source.hpp"

namespace vservo::hal {

class SeededRandomSource final : public RandomSource {
 public:
  explicit SeededRandomSource(std::uint64_t seed = 0) : state_(seed) {}

  std::uint32_t random_u32() override {
    state_ += 0x9E3779B97F4A7C15ULL;
    std::uint64_t z = state_;
    z = (z ^ (z >> 30U)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27U)) * 0x94D049BB133111EBULL;
    return static_cast<std::uint32_t>((z ^ (z >> 31U)) >> 32U);
  }

 private:
  std::uint64_t state_;
};

}  // namespace vservo::hal
