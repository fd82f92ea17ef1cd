#include "vservo/sim/scene/occluder.hpp"

#include <cmath>

namespace vservo::sim::scene {

namespace {

// How far the board reaches below the image.
constexpr double kReach = 2000.0;  // pixels

double leading_edge_u(const Occluder& o, const PinholeCamera& camera, double v) {
  return o.leading_u + (v - camera.v0) * std::tan(o.tilt);
}

}  // namespace

std::vector<Eigen::Vector3d> Occluder::corners(const PinholeCamera& camera) const {
  const double bottom_v = camera.height + kReach;
  const double top_u = leading_edge_u(*this, camera, top_v);
  const double bottom_u = leading_edge_u(*this, camera, bottom_v);
  const Eigen::Vector2d image[4] = {
      {top_u, top_v}, {top_u + width, top_v}, {bottom_u + width, bottom_v}, {bottom_u, bottom_v}};
  std::vector<Eigen::Vector3d> c;
  for (const auto& p : image) c.emplace_back(depth * camera.ray(p.x(), p.y()));
  return c;
}

bool Occluder::covers(const PinholeCamera& camera, double u, double v) const {
  return v >= top_v && u >= leading_edge_u(*this, camera, v) && u <= leading_edge_u(*this, camera, v) + width;
}

Texture occluder_texture(std::uint64_t seed) {
  TextureSpec spec;
  spec.period_s = spec.period_t = 0.4;
  spec.cell = 0.02;
  spec.base = 150.0;
  spec.amplitude = 35.0;
  spec.texel = 0.001;
  return make_texture(spec, seed);
}

}  // namespace vservo::sim::scene
