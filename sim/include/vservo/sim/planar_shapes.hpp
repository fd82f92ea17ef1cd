// Planar objects used by the simulation, the samples and the tests, in their own frame (metres,
// on the plane z = 0, centred near the origin).
#pragma once

#include <vector>

#include <Eigen/Core>

namespace vservo::sim {

// A non-symmetric object of complex shape about 21 cm × 15 cm, the stand-in for the cut-out of
// paper §2.2.1: non-convex, no symmetry axis, a clear third-order signature.
inline std::vector<Eigen::Vector2d> complex_shape() {
  return {{-0.10, -0.03}, {-0.04, -0.06}, {0.02, -0.05}, {0.07, -0.08}, {0.11, -0.04},
          {0.08, 0.00},   {0.10, 0.05},   {0.03, 0.04},  {-0.01, 0.07}, {-0.06, 0.03}};
}

}  // namespace vservo::sim
