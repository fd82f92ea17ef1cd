// The distance feature's analytic row against central finite differences of the distance under
// small camera motions cMo ← exp(ε e_k)⁻¹ cMo.
#include <random>

#include <catch2/catch.hpp>

#include "vservo/common/se3.hpp"
#include "vservo/tracker/point_line_feature.hpp"

using namespace vservo;
using namespace vservo::tracker;

namespace {

double distance_at(const Pose<double>& cMo, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double x, double y) {
  return point_line_distance(project_line(cMo * a, cMo * b), x, y).distance;
}

InteractionRow numeric_row(const Pose<double>& cMo, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double x,
                           double y) {
  const double h = 1e-6;
  InteractionRow row;
  for (int k = 0; k < 6; ++k) {
    Twist<double> xi = Twist<double>::Zero();
    xi[k] = h;
    const double plus = distance_at(twist_exp(xi).inverse() * cMo, a, b, x, y);
    const double minus = distance_at(twist_exp(Twist<double>(-xi)).inverse() * cMo, a, b, x, y);
    row[k] = (plus - minus) / (2.0 * h);
  }
  return row;
}

}  // namespace

TEST_CASE("point_line_row_matches_finite_differences") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    Pose<double> cMo = Pose<double>::Identity();
    cMo.linear() = rotation_exp(Eigen::Vector3d(unit(rng), unit(rng), unit(rng)));
    cMo.translation() = Eigen::Vector3d(0.1 * unit(rng), 0.1 * unit(rng), 0.5 + 0.2 * unit(rng));
    const Eigen::Vector3d a(0.1 * unit(rng), 0.1 * unit(rng), 0.1 * unit(rng));
    const Eigen::Vector3d b(0.1 * unit(rng), 0.1 * unit(rng), 0.1 * unit(rng));
    const double x = 0.3 * unit(rng), y = 0.3 * unit(rng);
    const ProjectedLine line = project_line(cMo * a, cMo * b);
    REQUIRE(line.valid);
    const InteractionRow analytic = point_line_distance(line, x, y).row;
    const InteractionRow numeric = numeric_row(cMo, a, b, x, y);
    // Central differences with h = 1e-6 are accurate to ~h² · d³/dξ³ + ε/h ≈ 1e-10 here; 1e-7
    // relative to the row's norm leaves room and still catches any sign or factor error.
    CAPTURE(trial, analytic, numeric);
    REQUIRE((analytic - numeric).norm() <= 1e-7 * (1.0 + numeric.norm()));
  }
}

TEST_CASE("point_line_distance_is_signed_distance_in_the_image") {
  // The line through (0, 0, 1) and (1, 0, 1) is the image line y = 0; the point (0.3, 0.2) is 0.2 away.
  const ProjectedLine line = project_line({0.0, 0.0, 1.0}, {1.0, 0.0, 1.0});
  REQUIRE(line.valid);
  REQUIRE(std::abs(point_line_distance(line, 0.3, 0.2).distance) == Approx(0.2).margin(1e-12));
  REQUIRE(point_line_distance(line, 0.7, 0.0).distance == Approx(0.0).margin(1e-12));
}

TEST_CASE("project_line_refuses_a_line_through_the_optical_centre") {
  REQUIRE_FALSE(project_line({0.0, 0.0, 1.0}, {0.0, 0.0, 2.0}).valid);
}
