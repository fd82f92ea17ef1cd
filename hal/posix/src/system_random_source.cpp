#include "vservo/hal/system_random_source.hpp"

#include <sys/random.h>

#include <cerrno>
#include <system_error>

namespace vservo::hal {

std::uint32_t SystemRandomSource::random_u32() {
  std::uint32_t value = 0;
  auto* bytes = reinterpret_cast<unsigned char*>(&value);  // NOLINT(cppcoreguidelines-pro-type-reinterpret-cast)
  std::size_t got = 0;
  while (got < sizeof value) {
    const ssize_t n = ::getrandom(bytes + got, sizeof value - got, 0);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw std::system_error(errno, std::generic_category(), "getrandom");
    got += static_cast<std::size_t>(n);
  }
  return value;
}

}  // namespace vservo::hal
