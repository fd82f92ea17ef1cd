// Random camera starts around a scenario's planar object, for the basin-of-convergence benchmark
// (docs/benchmarks.md, "Basin of convergence").
//
// The frames: the object lies on the plane z = 0 of its frame; the desired camera of the shipped
// scenarios looks along the object's +z (cMo = [0, 0, 0.5, 0, 0, 0]), so +z is the "plane
// normal" the tilt is measured from. A start is drawn as
//   look-at point L = (r cos β, r sin β, 0), r = R √u (uniform in the disc of radius R),
//   tilt τ ∈ [0, τmax], azimuth φ ∈ [0°, 360°), roll ρ ∈ [−ρmax, ρmax], distance D ∈ [Dmin, Dmax],
// all uniform. The optical axis is d = (sin τ cos φ, sin τ sin φ, cos τ) in the object frame (φ
// from the object's x axis toward its y axis); the camera's orientation is
//   oRc = Rmin · Rz(ρ),  Rmin = exp([τ (−sin φ, cos φ, 0)]×),
// the minimal rotation taking +z to d followed by the roll about the camera's own optical axis
// (positive ρ turns the camera's x axis toward its y axis, so the image turns by −ρ); its centre
// is oC = L − D d, so L lies on the optical axis at distance D. The start is cMo = (oRc, oC)⁻¹,
// the scenario's initial_pose convention ([t, θu] of cMo, docs/scenarios.md).
//
// A draw is kept when the whole object is in the image with a margin (ObjectInView), otherwise
// redrawn from the same stream: start k of seed s is always the same.
#pragma once

#include <cstdint>

#include <Eigen/Core>

#include "vservo/common/se3.hpp"
#include "vservo/sil/object_in_view.hpp"

namespace vservo::sil {

struct StartDistribution {
  double look_at_radius = 0.03;  // m
  double tilt_max_deg = 30.0;
  double roll_max_deg = 60.0;
  double distance_min = 0.42;  // m
  double distance_max = 0.65;  // m
  double margin_px = 5.0;      // of the object's outline from the image border
  int max_draws = 1000;        // per start, before giving up
};

struct CameraStart {
  int index = 0;
  double tilt_deg = 0.0;
  double azimuth_deg = 0.0;
  double roll_deg = 0.0;
  double distance = 0.0;  // m, from the camera centre to the look-at point
  Eigen::Vector2d look_at = Eigen::Vector2d::Zero();  // on the object plane, object frame, m
  Pose<double> cMo = Pose<double>::Identity();
  int rejected = 0;  // draws rejected (object not wholly in view) before this one
};

// The start pose of the parameters (the geometry above).
Pose<double> camera_start_pose(double tilt_deg, double azimuth_deg, double roll_deg, double distance,
                               const Eigen::Vector2d& look_at);

// Start `index` of `seed`: the first draw of its own random stream that shows the object.
// Throws std::runtime_error when max_draws draws all fail (the distribution cannot show it).
CameraStart draw_start(const ObjectInView& in_view, const StartDistribution& distribution, std::uint64_t seed,
                       int index);

}  // namespace vservo::sil
