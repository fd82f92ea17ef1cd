// The limbs of a cylinder — the two image lines where its surface turns away from the camera — and
// their interaction rows (Comport et al. 2006 track cylinders by them; the derivation here is the
// tangency constraint differentiated, checked against finite differences).
//
// A limb is the trace n · (x, y, 1) = 0 of a plane through the optical centre tangent to the
// cylinder of axis point A, unit direction u and radius R: n ⟂ u, n · A = −R, |n| = 1. With
// w = (A · u) u − A, the perpendicular from the axis to the centre, D = |w|:
//   n = (R/D) ŵ ± sqrt(1 − R²/D²) (u × ŵ),
// and the contact generator runs through A + R n. Under a camera twist (v, ω) the object moves by
// Ẋ = −v − ω × X, so differentiating the three constraints gives the 3×3 system
//   u · ṅ = ω · (u × n),   A · ṅ = n · v + ω · (A × n),   n · ṅ = 0,
// and ρ = −n_z / k, θ = atan2(n_y, n_x) with k = |(n_x, n_y)| follow by the chain rule.
#pragma once

#include <array>

#include <Eigen/Core>

#include "vservo/tracker/point_line_feature.hpp"

namespace vservo::tracker {

struct CylinderLimb {
  ProjectedLine line;       // ρ, θ and their rows; line.valid false when the camera is inside
  Eigen::Vector3d first_c;  // contact generator, camera frame: over axis_first ...
  Eigen::Vector3d second_c; // ... and over axis_second
};

// side = 0 or 1 picks the sign of the (u × ŵ) term.
CylinderLimb cylinder_limb(const Eigen::Vector3d& axis_first_c, const Eigen::Vector3d& axis_second_c, double radius,
                           int side);

}  // namespace vservo::tracker
