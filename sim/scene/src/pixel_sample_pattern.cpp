#include "vservo/sim/scene/pixel_sample_pattern.hpp"

#include <stdexcept>

namespace vservo::sim::scene {

PixelSamplePattern fibonacci_lattice(int n, int g) {
  if (n < 1 || g < 0) throw std::invalid_argument("fibonacci_lattice: n >= 1, g >= 0");
  PixelSamplePattern p;
  for (int k = 0; k < n; ++k) {
    p.offsets.emplace_back((k + 0.5) / n - 0.5, ((g * k) % n + 0.5) / n - 0.5);
  }
  return p;
}

PixelSamplePattern default_sample_pattern() { return fibonacci_lattice(34, 21); }

}  // namespace vservo::sim::scene
