// The distance of an image point to the projection of a 3D line, and its interaction row
// (Comport, Marchand, Pressigout, Chaumette 2006, §3.2; line interaction after Espiau, Chaumette,
// Rives 1992). Normalised image coordinates; camera velocity v = (v, ω) in the camera frame.
//
// The image line x cos θ + y sin θ = ρ is the trace of the interpretation plane through the
// optical centre and the 3D line; with the 3D line also on a second plane A X + B Y + C Z + D = 0
// not through the centre,
//   λ_ρ = (A ρ cos θ + B ρ sin θ + C) / D,   λ_θ = (A sin θ − B cos θ) / D,
//   L_ρ = [λ_ρ cos θ, λ_ρ sin θ, −λ_ρ ρ, (1 + ρ²) sin θ, −(1 + ρ²) cos θ, 0],
//   L_θ = [λ_θ cos θ, λ_θ sin θ, −λ_θ ρ, −ρ cos θ, −ρ sin θ, −1].
// The distance of a fixed measured point (x, y) to the line is d = ρ − (x cos θ + y sin θ), with
// row L_d = L_ρ + α L_θ, α = x sin θ − y cos θ.
#pragma once

#include <Eigen/Core>

namespace vservo::tracker {

using InteractionRow = Eigen::Matrix<double, 1, 6>;

struct ProjectedLine {
  bool valid = false;  // false when the 3D line passes through the optical centre
  double rho = 0.0;
  double theta = 0.0;
  InteractionRow rho_row = InteractionRow::Zero();
  InteractionRow theta_row = InteractionRow::Zero();
};

// The line through a_c and b_c (camera frame, metres), θ fixed by the orientation a → b.
ProjectedLine project_line(const Eigen::Vector3d& a_c, const Eigen::Vector3d& b_c);

struct PointLineDistance {
  double distance = 0.0;
  InteractionRow row = InteractionRow::Zero();
};

PointLineDistance point_line_distance(const ProjectedLine& line, double x, double y);

}  // namespace vservo::tracker
