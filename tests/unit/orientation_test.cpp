// α: the principal-axis angle with its ω_z entry −1, lifted to a full turn by the third-order
// signature for non-symmetric objects, kept mod π for symmetric ones, and wrapped correctly.
#include <catch2/catch.hpp>

#include <cmath>

#include "planar_scene.hpp"
#include "vservo/core/feature_error.hpp"
#include "vservo/core/feature_interaction.hpp"

using namespace vservo;

namespace {

// The object turned by θ about the optical axis in the camera frame: its image turns by θ.
Pose<double> turned_camera(double theta) {
  return test::camera_pose(0.5, Eigen::Vector3d(0.0, 0.0, theta), 0.0, 0.0);
}

}  // namespace

TEST_CASE("oriented_alpha_follows_a_full_turn_of_a_non_symmetric_shape", "[orientation]") {
  const auto shape = test::complex_shape();
  const FeatureConfig config = FeatureConfig::for_object(ObjectSymmetry::non_symmetric);
  const auto ref = make_feature_reference(test::image_polygon_moments(turned_camera(0.0), shape), 0.5, config);
  REQUIRE(ref.status == FeatureStatus::ok);
  const double alpha0 = compute_features(test::image_polygon_moments(turned_camera(0.0), shape), config, ref.reference).s(kAlpha);
  for (int step = 0; step < 72; ++step) {
    const double theta = 2.0 * M_PI * step / 72.0;
    const auto f = compute_features(test::image_polygon_moments(turned_camera(theta), shape), config, ref.reference);
    REQUIRE(f.status == FeatureStatus::ok);
    INFO("theta " << theta);
    CHECK(wrap_angle(f.s(kAlpha) - alpha0 - theta, 2.0 * M_PI) == Approx(0.0).margin(1e-9));
  }
}

TEST_CASE("alpha_error_is_wrapped_to_the_shortest_turn", "[orientation]") {
  FeatureVector<double> s = FeatureVector<double>::Zero(), desired = FeatureVector<double>::Zero();
  s(kAlpha) = 3.0;
  desired(kAlpha) = -3.0;
  CHECK(feature_error(s, desired, AlphaMode::oriented)(kAlpha) == Approx(6.0 - 2.0 * M_PI));
  CHECK(feature_error(s, desired, AlphaMode::principal_axis)(kAlpha) == Approx(6.0 - 2.0 * M_PI));
  s(kAlpha) = 1.4;
  desired(kAlpha) = -1.4;
  CHECK(feature_error(s, desired, AlphaMode::oriented)(kAlpha) == Approx(2.8));
  CHECK(feature_error(s, desired, AlphaMode::principal_axis)(kAlpha) == Approx(2.8 - M_PI));
  CHECK(wrap_angle(M_PI, 2.0 * M_PI) == Approx(M_PI));
  CHECK(wrap_angle(-M_PI, 2.0 * M_PI) == Approx(M_PI));
}

TEST_CASE("principal_axis_alpha_of_a_rectangle_repeats_every_half_turn", "[orientation]") {
  const auto shape = test::rectangle(0.08, 0.04);
  const FeatureConfig config = FeatureConfig::for_object(ObjectSymmetry::centro_symmetric);
  const auto ref = make_feature_reference(test::image_polygon_moments(turned_camera(0.0), shape), 0.5, config);
  REQUIRE(ref.status == FeatureStatus::ok);
  for (double theta : {0.3, 0.3 + M_PI, -1.2, -1.2 + M_PI}) {
    const auto f = compute_features(test::image_polygon_moments(turned_camera(theta), shape), config, ref.reference);
    REQUIRE(f.status == FeatureStatus::ok);
    CHECK(wrap_angle(f.s(kAlpha) - theta, M_PI) == Approx(0.0).margin(1e-12));
  }
}

TEST_CASE("oriented_alpha_is_refused_for_a_symmetric_object", "[orientation]") {
  const auto m = test::image_polygon_moments(turned_camera(0.4), test::rectangle(0.08, 0.04));
  const auto ref = make_feature_reference(m, 0.5, FeatureConfig::for_object(ObjectSymmetry::non_symmetric));
  CHECK(ref.status == FeatureStatus::ambiguous_orientation);
}

TEST_CASE("alpha_is_refused_for_isotropic_second_moments", "[orientation]") {
  const auto m = test::image_polygon_moments(turned_camera(0.4), test::rectangle(0.05, 0.05));  // a square
  const FeatureConfig config = FeatureConfig::for_object(ObjectSymmetry::centro_symmetric);
  FeatureReference<double> ref;
  ref.desired_area = m(0, 0);
  ref.desired_depth = 0.5;
  CHECK(compute_features(m, config, ref).status == FeatureStatus::undefined_orientation);
}

TEST_CASE("alpha_row_has_minus_one_for_rotation_about_the_optical_axis", "[orientation]") {
  for (const auto& cMo : {turned_camera(0.3), test::camera_pose(0.7, Eigen::Vector3d(0.3, -0.2, 0.5), 0.05, 0.0)}) {
    const auto m = test::image_polygon_moments(cMo, test::complex_shape());
    const FeatureConfig config = FeatureConfig::for_object(ObjectSymmetry::non_symmetric);
    const auto ref = make_feature_reference(m, 0.5, config);
    const auto sample = compute_features_and_interaction(m, test::object_plane(cMo), config, ref.reference);
    REQUIRE(sample.status == FeatureStatus::ok);
    CHECK(sample.interaction(kAlpha, 5) == Approx(-1.0).epsilon(1e-12));
  }
}

TEST_CASE("features_reject_bad_moments_with_a_reason", "[features]") {
  const FeatureConfig config = FeatureConfig::for_object(ObjectSymmetry::non_symmetric);
  const FeatureReference<double> ref{0.01, 0.5, {1.0, 0.0, 0.0, 0.0}};
  MomentSet<double> empty;
  CHECK(compute_features(empty, config, ref).status == FeatureStatus::empty_region);
  MomentSet<double> nan = test::image_polygon_moments(turned_camera(0.0), test::complex_shape());
  nan.at(3, 1) = std::nan("");
  CHECK(compute_features(nan, config, ref).status == FeatureStatus::non_finite_input);
  MomentSet<double> inf = nan;
  inf.at(3, 1) = INFINITY;
  CHECK(compute_features(inf, config, ref).status == FeatureStatus::non_finite_input);
  // One point: no spread.
  const double x = 0.1, y = 0.2;
  CHECK(compute_features(point_moments(&x, &y, 1), config, ref).status == FeatureStatus::degenerate_spread);
  // A valid set with a NaN plane.
  const auto good = test::image_polygon_moments(turned_camera(0.0), test::complex_shape());
  CHECK(compute_features_and_interaction(good, Plane<double>{0.0, std::nan(""), 2.0}, config, ref).status ==
        FeatureStatus::non_finite_input);
  CHECK(make_feature_reference(good, -0.5, config).status == FeatureStatus::non_finite_input);
}
