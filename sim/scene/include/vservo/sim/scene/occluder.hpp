// A flat textured board held in front of the camera, parallel to the image plane at depth `depth`,
// that slides in from the right: its leading edge is a line tilted by `tilt` from the vertical,
// crossing the centre row at column `leading_u`; it is `width` pixels wide along the rows, and
// reaches from row `top_v` down beyond the image (so its top corners show).
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "vservo/sim/scene/pinhole_camera.hpp"
#include "vservo/sim/scene/texture.hpp"

namespace vservo::sim::scene {

struct Occluder {
  double leading_u = 0.0;
  double width = 288.0;  // pixels
  double top_v = 40.0;
  double tilt = 0.2;     // radians
  double depth = 0.27;   // metres
  const Texture* texture = nullptr;

  // Its corners in the camera frame (a convex quadrilateral at Z = depth).
  std::vector<Eigen::Vector3d> corners(const PinholeCamera& camera) const;
  // Whether image point (u, v) lies on the board.
  bool covers(const PinholeCamera& camera, double u, double v) const;
};

// The board's look: seeded smooth noise at clutter's scale (a hand, a tool, a sheet of card), so
// that its edges compete with the object's as real occluders' do.
Texture occluder_texture(std::uint64_t seed);

}  // namespace vservo::sim::scene
