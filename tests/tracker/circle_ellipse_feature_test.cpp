// The circle's ellipse distance: zero on the projected rim, and its row against finite differences.
#include <random>

#include <catch2/catch.hpp>
#include <Eigen/Geometry>

#include "vservo/common/se3.hpp"
#include "vservo/tracker/circle_ellipse_feature.hpp"

using namespace vservo;
using namespace vservo::tracker;

namespace {

CircleInCamera in_camera(const Pose<double>& cMo, const Eigen::Vector3d& c, const Eigen::Vector3d& n, double r) {
  return {cMo * c, cMo.linear() * n, r};
}

}  // namespace

TEST_CASE("ellipse_row_matches_finite_differences_on_the_rim") {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int trial = 0; trial < 100; ++trial) {
    Pose<double> cMo = Pose<double>::Identity();
    cMo.linear() = rotation_exp(Eigen::Vector3d(unit(rng), unit(rng), unit(rng)));
    cMo.translation() = Eigen::Vector3d(0.1 * unit(rng), 0.1 * unit(rng), 0.5 + 0.2 * unit(rng));
    const Eigen::Vector3d centre(0.05 * unit(rng), 0.05 * unit(rng), 0.05 * unit(rng));
    const Eigen::Vector3d normal = Eigen::Vector3d(unit(rng), unit(rng), unit(rng)).normalized();
    const double radius = 0.01 + 0.02 * (unit(rng) + 1.0);
    const CircleInCamera circle = in_camera(cMo, centre, normal, radius);
    // Skip views nearly edge-on (the ellipse degenerates into a segment).
    if (std::abs(circle.normal.dot(circle.centre.normalized())) < 0.2) continue;
    const Eigen::Vector3d e1 = normal.unitOrthogonal(), e2 = normal.cross(e1);
    for (int k = 0; k < 8; ++k) {
      const double phi = 0.785 * k + 0.1;
      const Eigen::Vector3d p = cMo * (centre + radius * (std::cos(phi) * e1 + std::sin(phi) * e2));
      const double x = p.x() / p.z(), y = p.y() / p.z();
      const EllipseDistance d = point_ellipse_distance(circle, x, y);
      REQUIRE(d.valid);
      // On the rim: f = 0 up to round-off of f's terms (~R² a² ≈ 1e-4 times ε).
      REQUIRE(std::abs(d.distance) < 1e-12);
      InteractionRow numeric;
      const double h = 1e-6;
      for (int j = 0; j < 6; ++j) {
        Twist<double> xi = Twist<double>::Zero();
        xi[j] = h;
        const double plus = point_ellipse_distance(in_camera(twist_exp(xi).inverse() * cMo, centre, normal, radius), x, y).distance;
        const double minus =
            point_ellipse_distance(in_camera(twist_exp(Twist<double>(-xi)).inverse() * cMo, centre, normal, radius), x, y).distance;
        numeric[j] = (plus - minus) / (2.0 * h);
      }
      // On the rim d's derivative is exactly ḟ/|∇f| (the normaliser's derivative multiplies f = 0);
      // central differences with h = 1e-6 are good to ~1e-9 relative here.
      CAPTURE(trial, k, d.row, numeric);
      REQUIRE((d.row - numeric).norm() <= 1e-6 * (1.0 + numeric.norm()));
    }
  }
}

TEST_CASE("ellipse_distance_is_the_image_distance_to_a_fronto_parallel_circle") {
  // A circle of radius 0.05 at depth 0.5 facing the camera projects to the circle of radius 0.1.
  const CircleInCamera circle{{0.0, 0.0, 0.5}, {0.0, 0.0, -1.0}, 0.05};
  for (double r : {0.09, 0.1, 0.105}) {
    const EllipseDistance d = point_ellipse_distance(circle, r, 0.0);
    REQUIRE(d.valid);
    // Sampson distance of a circle x² + y² = ρ²: (r² − ρ²)/(2r), first-order exact.
    REQUIRE(std::abs(d.distance) == Approx(std::abs(r * r - 0.01) / (2.0 * r)).margin(1e-12));
  }
}
