// The distance of an image point to the ellipse that a 3D circle projects to, and its interaction
// row. The circle (centre C, unit normal n, radius R, camera frame) is seen along the cone of rays
// m = (x, y, 1) that meet its plane within R of C:
//   f(m) = |a m − b C|² − R² b²,   a = n · C,  b = n · m,
// f = 0 being the image ellipse. The feature is the Sampson distance d = f / |∇f| (the first-order
// distance to the ellipse, normalised units), whose row on the ellipse is ḟ / |∇f| with, under a
// camera twist (v, ω) (Ċ = −v − ω × C, ṅ = −ω × n):
//   ȧ = −n · v,   ḃ = −ω · (n × m),   q̇ = ȧ m − ḃ C + b (v + ω × C),   ḟ = 2 q · q̇ − 2 R² b ḃ,
// q = a m − b C. (ViSP tracks circles by the five moments of the ellipse fitted to its sites; the
// per-site distance keeps circles, lines and limbs in one robust least-squares problem.)
#pragma once

#include <Eigen/Core>

#include "vservo/tracker/point_line_feature.hpp"

namespace vservo::tracker {

struct CircleInCamera {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // unit
  double radius = 0.0;
};

struct EllipseDistance {
  bool valid = false;  // false where the gradient vanishes (the ellipse's centre, a degenerate view)
  double distance = 0.0;
  InteractionRow row = InteractionRow::Zero();
  Eigen::Vector2d gradient = Eigen::Vector2d::Zero();  // ∇f in normalised image coordinates
};

EllipseDistance point_ellipse_distance(const CircleInCamera& circle, double x, double y);

}  // namespace vservo::tracker
