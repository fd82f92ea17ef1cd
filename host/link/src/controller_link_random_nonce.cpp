// ControllerLink::open_session() with a nonce of the operating system's random numbers: in a file
// of its own, so that a program that names its nonces (the target's test images) links no
// std::random_device.
#include <random>

#include "vservo/host/controller_link.hpp"

namespace vservo {

LinkStatus ControllerLink::open_session() {
  std::random_device entropy;
  std::uint32_t nonce = 0;
  while (nonce == 0) nonce = entropy();  // 0 is the boot's announcement, which asked for nothing
  return open_session(nonce);
}

}  // namespace vservo
