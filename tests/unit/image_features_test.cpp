// Features from a binarised 640×480 image against the features of the exact moments of the same
// polygon: the staircase of boundary pixels is the only difference. xn, yn, an (metres at the
// desired-depth scale) and α (radians) agree to 1e-3. The invariants are ratios of degree-4
// polynomials in third-order moments, which amplify the staircase: they agree to 5e-3 of their
// magnitude (measured up to 3e-3 here), see docs/math.md.
// The object spans about 300 px (the paper's images are filled by their object); the staircase
// error of a moment falls as (size in pixels)^-1.5, and at half that size the third-order
// invariants drift to 2e-3. Poses are generic: a fronto-parallel pose puts this object's vertices
// on the pixel lattice, where the staircase no longer averages out.
#include <catch2/catch.hpp>

#include "planar_scene.hpp"
#include "vservo/core/moment_features.hpp"
#include "vservo/host/dense_moments.hpp"
#include "vservo/sim/polygon_rasterizer.hpp"

using namespace vservo;

namespace {

cv::Mat render(const CameraIntrinsics& camera, const Pose<double>& cMo, const std::vector<Eigen::Vector2d>& shape) {
  const test::ImagePoints image = test::project(cMo, shape);
  std::vector<cv::Point2d> pixels;
  for (std::size_t k = 0; k < image.x.size(); ++k) {
    pixels.emplace_back(camera.u0 + camera.px * image.x[k], camera.v0 + camera.py * image.y[k]);
  }
  cv::Mat gray(camera.height, camera.width, CV_8UC1, cv::Scalar(20));
  sim::rasterize_polygon(gray, pixels, 230);
  return gray;
}

}  // namespace

TEST_CASE("image_features_agree_with_exact_polygon_features_to_1e-3", "[host][features]") {
  const CameraIntrinsics camera;  // 640×480, f = 600 px
  const DenseMomentEngine engine(camera);
  const auto shape = test::complex_shape();
  const FeatureConfig configs[] = {FeatureConfig::for_object(ObjectSymmetry::non_symmetric),
                                   {Invariant::sx, Invariant::sy, AlphaMode::oriented},
                                   {Invariant::c8, Invariant::c10, AlphaMode::oriented}};
  const Pose<double> poses[] = {test::camera_pose(0.4, Eigen::Vector3d(0.05, -0.03, 0.4), 0.01, 0.005),
                                test::camera_pose(0.42, Eigen::Vector3d(0.3, -0.2, 0.8), 0.04, -0.03),
                                test::camera_pose(0.38, Eigen::Vector3d(-0.4, 0.3, -1.5), -0.03, 0.02)};
  for (const auto& config : configs) {
    const auto ref = make_feature_reference(test::image_polygon_moments(poses[0], shape), 0.5, config);
    REQUIRE(ref.status == FeatureStatus::ok);
    for (const auto& cMo : poses) {
      const auto exact = compute_features(test::image_polygon_moments(cMo, shape), config, ref.reference);
      const auto measured = compute_features(engine.compute(render(camera, cMo, shape), {127, ObjectPolarity::bright}),
                                             config, ref.reference);
      REQUIRE(exact.status == FeatureStatus::ok);
      REQUIRE(measured.status == FeatureStatus::ok);
      INFO(invariant_name(config.first) << "," << invariant_name(config.second) << "\n exact    " << exact.s.transpose()
                                        << "\n measured " << measured.s.transpose());
      for (int k : {kXn, kYn, kAn, kAlpha}) CHECK(std::abs(measured.s(k) - exact.s(k)) < 1e-3);
      for (int k : {kR1, kR2}) CHECK(std::abs(measured.s(k) - exact.s(k)) < 5e-3 * std::max(std::abs(exact.s(k)), 0.1));
    }
  }
}
