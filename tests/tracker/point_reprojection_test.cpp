// The point reprojection feature's analytic rows against central finite differences of the error
// under small camera motions cMo ← exp(ε e_k)⁻¹ cMo, the convention of estimate_pose.
#include <random>

#include <catch2/catch.hpp>

#include "vservo/common/se3.hpp"
#include "vservo/tracker/point_reprojection.hpp"

using namespace vservo;
using namespace vservo::tracker;

namespace {

Eigen::Matrix<double, 2, 6> numeric_rows(const PointObservation& o, const Pose<double>& cMo) {
  const double h = 1e-6;
  Eigen::Matrix<double, 2, 6> rows;
  for (int k = 0; k < 6; ++k) {
    Twist<double> xi = Twist<double>::Zero();
    xi[k] = h;
    const Eigen::Vector2d plus = point_reprojection(o, twist_exp(xi).inverse() * cMo).error;
    const Eigen::Vector2d minus = point_reprojection(o, twist_exp(Twist<double>(-xi)).inverse() * cMo).error;
    rows.col(k) = (plus - minus) / (2.0 * h);
  }
  return rows;
}

}  // namespace

TEST_CASE("point_reprojection_rows_match_finite_differences") {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    Pose<double> cMo = Pose<double>::Identity();
    cMo.linear() = rotation_exp(Eigen::Vector3d(unit(rng), unit(rng), unit(rng)));
    cMo.translation() = Eigen::Vector3d(0.1 * unit(rng), 0.1 * unit(rng), 0.6 + 0.2 * unit(rng));
    PointObservation o;
    o.point_o = 0.15 * Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
    o.x = 0.3 * unit(rng);
    o.y = 0.3 * unit(rng);
    const PointReprojection r = point_reprojection(o, cMo);
    REQUIRE(r.valid);
    REQUIRE((r.rows - numeric_rows(o, cMo)).cwiseAbs().maxCoeff() < 1e-7);
  }
}

TEST_CASE("point_reprojection_error_is_the_projection_minus_the_measurement") {
  PointObservation o;
  o.point_o = Eigen::Vector3d(0.1, -0.05, 0.0);
  o.x = 0.2;
  o.y = -0.1;
  Pose<double> cMo = Pose<double>::Identity();
  cMo.translation() = Eigen::Vector3d(0.0, 0.0, 0.5);
  const PointReprojection r = point_reprojection(o, cMo);
  REQUIRE(r.valid);
  REQUIRE(r.error.x() == Approx(0.0).margin(1e-15));
  REQUIRE(r.error.y() == Approx(0.0).margin(1e-15));
}

TEST_CASE("point_behind_the_camera_has_no_reprojection") {
  PointObservation o;
  o.point_o = Eigen::Vector3d(0.0, 0.0, -1.0);
  REQUIRE_FALSE(point_reprojection(o, Pose<double>::Identity()).valid);
}
