// Every raw-moment interaction row (Chaumette 2004) against central finite differences of the
// exact moments of a planar polygon / point set seen by a camera moved by small twists, on
// tilted planes and off-centre poses.
//
// Tolerance: central differences with step h = 1e-5 have truncation error ~h²·(third derivative)
// ≈ 1e-10 relative and rounding ~ε/h ≈ 1e-11; 1e-5 relative (per row, ∞-norm) leaves a margin of
// 10⁴ while any wrong coefficient or sign in a row shows up as an O(1) relative error.
#include <catch2/catch.hpp>

#include <random>

#include "planar_scene.hpp"
#include "vservo/core/moment_interaction.hpp"

using namespace vservo;

namespace {

using Moments = MomentSet<double> (*)(const Pose<double>&, const std::vector<Eigen::Vector2d>&);

void check_rows_against_finite_differences(const std::vector<Eigen::Vector2d>& object, const Pose<double>& cMo,
                                           Moments moments_of) {
  const double h = 1e-5;
  const MomentSet<double> m = moments_of(cMo, object);
  const Plane<double> plane = test::object_plane(cMo);
  Eigen::Matrix<double, kMomentCount, 6> fd;
  for (int axis = 0; axis < 6; ++axis) {
    const MomentSet<double> plus = moments_of(test::move_camera(cMo, h * test::unit_twist(axis)), object);
    const MomentSet<double> minus = moments_of(test::move_camera(cMo, -h * test::unit_twist(axis)), object);
    for (int k = 0; k < kMomentCount; ++k) fd(k, axis) = (plus.m[static_cast<std::size_t>(k)] - minus.m[static_cast<std::size_t>(k)]) / (2 * h);
  }
  for_each_moment(kMaxInteractionOrder, [&](int i, int j, int index) {
    const InteractionRow<double> row = moment_interaction_row(m, i, j, plane);
    const InteractionRow<double> numeric = fd.row(index);
    const double scale = std::max(row.cwiseAbs().maxCoeff(), numeric.cwiseAbs().maxCoeff());
    INFO("m" << i << j << "\n analytic " << row << "\n numeric  " << numeric);
    CHECK((row - numeric).cwiseAbs().maxCoeff() <= 1e-5 * scale);
  });
}

std::vector<Pose<double>> test_poses() {
  return {test::camera_pose(0.5),                                        // fronto-parallel, centred
          test::camera_pose(0.6, Eigen::Vector3d(0.4, -0.3, 0.2), 0.05, -0.04),  // tilted ~30°, off-centre
          test::camera_pose(0.8, Eigen::Vector3d(-0.6, 0.2, 1.2), -0.1, 0.08),   // strongly tilted and turned
          test::camera_pose(0.35, Eigen::Vector3d(0.1, 0.5, -2.0), 0.02, 0.1)};
}

}  // namespace

TEST_CASE("dense_moment_rows_match_finite_differences_of_polygon_moments", "[interaction]") {
  for (const auto& cMo : test_poses()) check_rows_against_finite_differences(test::complex_shape(), cMo, test::image_polygon_moments);
  std::mt19937 rng(11);
  for (int trial = 0; trial < 3; ++trial) {
    check_rows_against_finite_differences(test::random_polygon(rng, 12, 0.15), test_poses()[1], test::image_polygon_moments);
  }
}

TEST_CASE("discrete_moment_rows_match_finite_differences_of_point_moments", "[interaction]") {
  std::mt19937 rng(13);
  const auto points = test::random_points(rng, 25, 0.1);
  for (const auto& cMo : test_poses()) check_rows_against_finite_differences(points, cMo, test::image_point_moments);
}

TEST_CASE("area_row_matches_chaumette_closed_form", "[interaction]") {
  // L_a = [−aA, −aB, a(3/Zg − C), 3a yg, −3a xg, 0] with 1/Zg = A xg + B yg + C (Chaumette 2004).
  const Pose<double> cMo = test_poses()[2];
  const MomentSet<double> m = test::image_polygon_moments(cMo, test::complex_shape());
  const Plane<double> p = test::object_plane(cMo);
  const double a = m(0, 0), xg = m(1, 0) / a, yg = m(0, 1) / a;
  const double inv_zg = p.a * xg + p.b * yg + p.c;
  InteractionRow<double> expected;
  expected << -a * p.a, -a * p.b, a * (3 * inv_zg - p.c), 3 * a * yg, -3 * a * xg, 0.0;
  const InteractionRow<double> row = moment_interaction_row(m, 0, 0, p);
  CHECK((row - expected).cwiseAbs().maxCoeff() < 1e-14);
}
