// Where the controller's unpredictable numbers come from: the session value it draws at start and
// at every session request (docs/protocol.md, "Authentication"). A session value must not repeat
// across boots, or a capture of an old session would replay into the new one: a board's backend is
// its true random number generator; the Linux port's is getrandom(2).
#pragma once

#include <cstdint>

namespace vservo::hal {

class RandomSource {
 public:
  virtual ~RandomSource() = default;
  RandomSource() = default;
  RandomSource(const RandomSource&) = delete;
  RandomSource& operator=(const RandomSource&) = delete;

  virtual std::uint32_t random_u32() = 0;
};

}  // namespace vservo::hal
