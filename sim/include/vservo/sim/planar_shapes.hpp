// Planar objects used by the simulation, the samples and the tests, in their own frame (metres,
// on the plane z = 0, centred near the origin).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

namespace vservo::sim {

// A non-symmetric object of complex shape about 21 cm × 15 cm, the stand-in for the cut-out of
// paper §2.2.1: non-convex, no symmetry axis, a clear third-order signature.
inline std::vector<Eigen::Vector2d> complex_shape() {
  return {{-0.10, -0.03}, {-0.04, -0.06}, {0.02, -0.05}, {0.07, -0.08}, {0.11, -0.04},
          {0.08, 0.00},   {0.10, 0.05},   {0.03, 0.04},  {-0.01, 0.07}, {-0.06, 0.03}};
}

// An L bracket 16 × 12 cm with 5 cm arms, its area centroid at the origin: non-convex, one
// symmetry axis only if the arms were equal (they are not).
inline std::vector<Eigen::Vector2d> l_bracket_shape() {
  // Centroid of the two arms (16 × 5 cm at (0, −3.5), 5 × 7 cm at (−5.5, 2.5) cm): (−1.67, −1.67) cm.
  const Eigen::Vector2d c(-0.055 * 0.0035 / 0.0115, (-0.035 * 0.008 + 0.025 * 0.0035) / 0.0115);
  std::vector<Eigen::Vector2d> ring = {{-0.08, -0.06}, {0.08, -0.06}, {0.08, -0.01},
                                       {-0.03, -0.01}, {-0.03, 0.06}, {-0.08, 0.06}};
  for (Eigen::Vector2d& v : ring) v -= c;
  return ring;
}

// A convex hexagon about 19 × 14 cm with unequal sides and angles: no symmetry, and a
// third-order signature strong enough for an oriented α (a more regular one is refused as
// ambiguous).
inline std::vector<Eigen::Vector2d> irregular_hexagon_shape() {
  return {{-0.09, -0.04}, {0.00, -0.07}, {0.10, -0.04}, {0.07, 0.03}, {-0.01, 0.07}, {-0.08, 0.02}};
}

// A scalene triangle about 19 × 12 cm.
inline std::vector<Eigen::Vector2d> triangle_shape() { return {{-0.09, -0.05}, {0.10, -0.03}, {-0.02, 0.07}}; }

// A convex quadrilateral about 17 × 13 cm, no two sides parallel or equal.
inline std::vector<Eigen::Vector2d> quadrilateral_shape() {
  return {{-0.08, -0.05}, {0.09, -0.06}, {0.06, 0.05}, {-0.05, 0.07}};
}

// A 20 × 10 cm rectangle with one corner moved 5 mm along x: nearly centro-symmetric, so its
// third-order moments (which fix α beyond π and feed the invariants) are small — too small for
// the controller's oriented α, which refuses it as ambiguous.
inline std::vector<Eigen::Vector2d> near_symmetric_shape() {
  return {{-0.10, -0.05}, {0.10, -0.05}, {0.105, 0.05}, {-0.10, 0.05}};
}

// An arrow 20 × 12 cm pointing along +x: non-convex, mirror-symmetric about the x axis but not
// centro-symmetric (a mirror is no rotation, so the plane's pose is still unique).
inline std::vector<Eigen::Vector2d> arrow_shape() {
  return {{-0.10, -0.025}, {0.02, -0.025}, {0.02, -0.06}, {0.10, 0.0},
          {0.02, 0.06},    {0.02, 0.025},  {-0.10, 0.025}};
}

// A convex pentagon about 18 × 15 cm with unequal sides and angles.
inline std::vector<Eigen::Vector2d> pentagon_shape() {
  return {{-0.07, -0.07}, {0.06, -0.06}, {0.09, 0.02}, {0.00, 0.08}, {-0.09, 0.01}};
}

// The named test shapes: {name, ring}.
struct NamedShape {
  std::string name;
  std::vector<Eigen::Vector2d> ring;
};

inline std::vector<NamedShape> shape_catalogue() {
  return {{"complex", complex_shape()},         {"lbracket", l_bracket_shape()},
          {"hexagon", irregular_hexagon_shape()}, {"triangle", triangle_shape()},
          {"quadrilateral", quadrilateral_shape()}, {"near_symmetric", near_symmetric_shape()},
          {"arrow", arrow_shape()},               {"pentagon", pentagon_shape()}};
}

}  // namespace vservo::sim
