// Cylinder limbs: tangent to the cylinder, and their distance rows against finite differences.
#include <random>

#include <catch2/catch.hpp>

#include "vservo/common/se3.hpp"
#include "vservo/tracker/cylinder_limbs.hpp"

using namespace vservo;
using namespace vservo::tracker;

namespace {

struct Cylinder {
  Eigen::Vector3d a, b;
  double r;
};

double limb_distance(const Pose<double>& cMo, const Cylinder& c, int side, double x, double y) {
  return point_line_distance(cylinder_limb(cMo * c.a, cMo * c.b, c.r, side).line, x, y).distance;
}

}  // namespace

TEST_CASE("limb_row_matches_finite_differences") {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  int tested = 0;
  for (int trial = 0; trial < 200; ++trial) {
    Pose<double> cMo = Pose<double>::Identity();
    cMo.linear() = rotation_exp(Eigen::Vector3d(unit(rng), unit(rng), unit(rng)));
    cMo.translation() = Eigen::Vector3d(0.1 * unit(rng), 0.1 * unit(rng), 0.5 + 0.2 * unit(rng));
    const Cylinder c{{0.05 * unit(rng), 0.05 * unit(rng), -0.05}, {0.05 * unit(rng), 0.05 * unit(rng), 0.05},
                     0.01 + 0.02 * (unit(rng) + 1.0)};
    const double x = 0.3 * unit(rng), y = 0.3 * unit(rng);
    // Poses whose optical centre lies within (1.1 times) the infinite cylinder have no limbs.
    const Eigen::Vector3d a_c = cMo * c.a, u = (cMo * c.b - a_c).normalized();
    if ((a_c.dot(u) * u - a_c).norm() <= 1.1 * c.r) continue;
    ++tested;
    for (int side = 0; side < 2; ++side) {
      const CylinderLimb limb = cylinder_limb(cMo * c.a, cMo * c.b, c.r, side);
      CAPTURE(trial, (cMo * c.a).transpose(), (cMo * c.b).transpose(), c.r);
      REQUIRE(limb.line.valid);
      const InteractionRow analytic = point_line_distance(limb.line, x, y).row;
      InteractionRow numeric;
      const double h = 1e-6;
      for (int k = 0; k < 6; ++k) {
        Twist<double> xi = Twist<double>::Zero();
        xi[k] = h;
        numeric[k] = (limb_distance(twist_exp(xi).inverse() * cMo, c, side, x, y) -
                      limb_distance(twist_exp(Twist<double>(-xi)).inverse() * cMo, c, side, x, y)) /
                     (2.0 * h);
      }
      // Central differences, h = 1e-6: truncation ~h² and round-off ~ε/h ≈ 1e-10; 1e-7 relative
      // catches any wrong term.
      CAPTURE(side, analytic, numeric);
      REQUIRE((analytic - numeric).norm() <= 1e-7 * (1.0 + numeric.norm()));
    }
  }
  REQUIRE(tested >= 150);
}

TEST_CASE("limb_plane_is_tangent_to_the_cylinder") {
  const Eigen::Vector3d a(0.02, -0.05, 0.5), b(0.03, 0.06, 0.55);
  const double r = 0.02;
  for (int side = 0; side < 2; ++side) {
    const CylinderLimb limb = cylinder_limb(a, b, r, side);
    REQUIRE(limb.line.valid);
    // The contact generator is on the cylinder (distance r from the axis) and its projection is
    // on the limb line.
    const Eigen::Vector3d u = (b - a).normalized();
    const Eigen::Vector3d p = limb.first_c;
    REQUIRE((p - a - (p - a).dot(u) * u).norm() == Approx(r).epsilon(1e-12));
    REQUIRE(point_line_distance(limb.line, p.x() / p.z(), p.y() / p.z()).distance == Approx(0.0).margin(1e-12));
    // Every other point of the cylinder's circle at a is on one side of the limb plane.
    const Eigen::Vector3d e1 = u.unitOrthogonal(), e2 = u.cross(e1);
    double sign = 0.0;
    for (int k = 0; k < 360; ++k) {
      const double phi = k * 3.14159265358979323846 / 180.0;
      const Eigen::Vector3d q = a + r * (std::cos(phi) * e1 + std::sin(phi) * e2);
      const double d = point_line_distance(limb.line, q.x() / q.z(), q.y() / q.z()).distance;
      if (std::abs(d) < 1e-9) continue;
      if (sign == 0.0) sign = d > 0 ? 1.0 : -1.0;
      REQUIRE(d * sign > -1e-12);
    }
  }
}

TEST_CASE("limb_is_invalid_from_inside_the_cylinder") {
  REQUIRE_FALSE(cylinder_limb({0.0, -0.1, 0.01}, {0.0, 0.1, 0.01}, 0.05, 0).line.valid);
}
