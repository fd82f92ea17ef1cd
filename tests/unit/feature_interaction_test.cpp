// The interaction matrix of every feature (xn, yn, an, each of the 14 invariants, α), obtained by
// the chain rule through Jets, against central finite differences of the features of the exact
// moments of a camera moved by small twists — dense regions and point sets, tilted planes,
// off-centre poses. Same tolerance argument as moment_interaction_test.cpp: 1e-5 relative per row.
#include <catch2/catch.hpp>

#include <random>

#include "planar_scene.hpp"
#include "vservo/core/feature_error.hpp"
#include "vservo/core/feature_interaction.hpp"

using namespace vservo;

namespace {

using Moments = MomentSet<double> (*)(const Pose<double>&, const std::vector<Eigen::Vector2d>&);

struct Case {
  std::vector<Eigen::Vector2d> object;
  Moments moments_of;
  const char* name;
};

const Invariant kPairs[][2] = {{Invariant::c1, Invariant::c2}, {Invariant::c3, Invariant::c4},
                               {Invariant::c5, Invariant::c6}, {Invariant::c7, Invariant::c8},
                               {Invariant::c9, Invariant::c10}, {Invariant::sx, Invariant::sy},
                               {Invariant::px, Invariant::py}};

void check_features_against_finite_differences(const Case& c, const Pose<double>& desired, const Pose<double>& cMo) {
  const double h = 1e-5;
  for (const auto& pair : kPairs) {
    const FeatureConfig config{pair[0], pair[1], AlphaMode::oriented};
    const auto ref = make_feature_reference(c.moments_of(desired, c.object), 0.5, config);
    REQUIRE(ref.status == FeatureStatus::ok);
    const FeatureSample<double> sample =
        compute_features_and_interaction(c.moments_of(cMo, c.object), test::object_plane(cMo), config, ref.reference);
    REQUIRE(sample.status == FeatureStatus::ok);
    InteractionMatrix<double> fd;
    for (int axis = 0; axis < 6; ++axis) {
      const auto plus = compute_features(c.moments_of(test::move_camera(cMo, h * test::unit_twist(axis)), c.object), config, ref.reference);
      const auto minus = compute_features(c.moments_of(test::move_camera(cMo, -h * test::unit_twist(axis)), c.object), config, ref.reference);
      REQUIRE(plus.status == FeatureStatus::ok);
      REQUIRE(minus.status == FeatureStatus::ok);
      fd.col(axis) = feature_error(plus.s, minus.s, AlphaMode::oriented) / (2 * h);
    }
    for (int k = 0; k < kFeatureCount; ++k) {
      const auto row = sample.interaction.row(k);
      const auto numeric = fd.row(k);
      const double scale = std::max(row.cwiseAbs().maxCoeff(), numeric.cwiseAbs().maxCoeff());
      INFO(c.name << " invariants " << invariant_name(pair[0]) << "," << invariant_name(pair[1]) << " feature " << k
                  << "\n analytic " << row << "\n numeric  " << numeric);
      CHECK((row - numeric).cwiseAbs().maxCoeff() <= 1e-5 * scale);
    }
  }
}

}  // namespace

TEST_CASE("feature_rows_match_finite_differences_for_dense_regions", "[interaction]") {
  const Case c{test::complex_shape(), test::image_polygon_moments, "dense complex shape"};
  const Pose<double> desired = test::camera_pose(0.5);
  check_features_against_finite_differences(c, desired, test::camera_pose(0.5));
  check_features_against_finite_differences(c, desired, test::camera_pose(0.6, Eigen::Vector3d(0.4, -0.3, 0.2), 0.05, -0.04));
  check_features_against_finite_differences(c, desired, test::camera_pose(0.8, Eigen::Vector3d(-0.5, 0.2, 1.2), -0.1, 0.08));
}

TEST_CASE("feature_rows_match_finite_differences_for_point_sets", "[interaction]") {
  std::mt19937 rng(17);
  const Case c{test::random_points(rng, 20, 0.1), test::image_point_moments, "point set"};
  const Pose<double> desired = test::camera_pose(0.5);
  check_features_against_finite_differences(c, desired, test::camera_pose(0.5));
  check_features_against_finite_differences(c, desired, test::camera_pose(0.6, Eigen::Vector3d(0.4, -0.3, 0.2), 0.05, -0.04));
  check_features_against_finite_differences(c, desired, test::camera_pose(0.7, Eigen::Vector3d(-0.3, 0.4, -2.5), 0.08, 0.02));
}

TEST_CASE("jet_arithmetic_matches_finite_differences", "[interaction]") {
  // f(x, y) = atan2(sqrt(x) y, x − y) · cos(y) / (1 + x y): every Jet operation in one expression.
  using J = Jet<double, 2>;
  auto f = [](auto x, auto y) {
    using std::atan2;
    using std::cos;
    using std::sqrt;
    return atan2(sqrt(x) * y, x - y) * cos(y) / (1.0 + x * y) - sin(x) * 0.5;
  };
  const double x0 = 0.7, y0 = -0.3, h = 1e-6;
  const J jx(x0, J::Gradient(1, 0)), jy(y0, J::Gradient(0, 1));
  const J r = f(jx, jy);
  CHECK(r.a == Approx(f(x0, y0)).epsilon(1e-15));
  CHECK(r.v(0) == Approx((f(x0 + h, y0) - f(x0 - h, y0)) / (2 * h)).epsilon(1e-8));
  CHECK(r.v(1) == Approx((f(x0, y0 + h) - f(x0, y0 - h)) / (2 * h)).epsilon(1e-8));
}
