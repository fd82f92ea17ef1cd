// Features from a binarised 640×480 image against the features of the exact moments of the same
// polygon, over 24 generic poses (object 270–380 px across, tilted up to 17°, turned through a
// full circle). The staircase of boundary pixels is the only difference; it acts like noise whose
// effect on a moment falls as (size in pixels)^-1.5. Measured here (docs/math.md):
//   xn, yn, an: ≤ 3.7e-4 relative;  α: ≤ 1.3e-3 rad;
//   invariants: median 1.4e-3 relative, worst 2.8e-2 (c4, c6 and s_x, s_y are built on third-order
//   moments, small for this shape, which the staircase disturbs most).
// The bounds below sit above those by a margin; any error in the moment engine, the camera
// convention (u0, v0, px, py) or the features shows up as O(1e-2 … 1) on xn, yn, an, α.
#include <catch2/catch.hpp>

#include <algorithm>

#include "planar_scene.hpp"
#include "vservo/core/moment_features.hpp"
#include "vservo/host/dense_moments.hpp"
#include "vservo/sim/polygon_rasterizer.hpp"

using namespace vservo;

namespace {

struct Rendered {
  cv::Mat image;
  bool inside = true;  // the whole object is in the image (else the comparison is meaningless)
};

Rendered render(const CameraIntrinsics& camera, const Pose<double>& cMo, const std::vector<Eigen::Vector2d>& shape) {
  const test::ImagePoints image = test::project(cMo, shape);
  std::vector<cv::Point2d> pixels;
  Rendered out;
  for (std::size_t k = 0; k < image.x.size(); ++k) {
    const cv::Point2d p(camera.u0 + camera.px * image.x[k], camera.v0 + camera.py * image.y[k]);
    out.inside = out.inside && p.x > 1 && p.x < camera.width - 2 && p.y > 1 && p.y < camera.height - 2;
    pixels.push_back(p);
  }
  out.image = cv::Mat(camera.height, camera.width, CV_8UC1, cv::Scalar(20));
  sim::rasterize_polygon(out.image, pixels, 230);
  return out;
}

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

}  // namespace

TEST_CASE("image_features_agree_with_exact_polygon_features", "[host][features]") {
  const CameraIntrinsics camera;  // 640×480, f = 600 px
  const DenseMomentEngine engine(camera);
  const auto shape = test::complex_shape();
  const FeatureConfig configs[] = {FeatureConfig::for_object(ObjectSymmetry::non_symmetric),
                                   {Invariant::c1, Invariant::c10, AlphaMode::oriented},
                                   {Invariant::sx, Invariant::sy, AlphaMode::oriented}};
  const auto ref_moments = test::image_polygon_moments(test::camera_pose(0.5), shape);
  std::vector<double> invariant_errors;
  int poses = 0;
  for (int t = 0; t < 24; ++t) {
    const double depth = (t % 3 == 0) ? 0.45 : (t % 3 == 1) ? 0.38 : 0.33;
    const Eigen::Vector3d tilt(0.3 * std::sin(t), -0.25 * std::cos(1.3 * t), 0.27 * t);
    const Pose<double> cMo = test::camera_pose(depth, tilt, 0.01 * std::sin(2.0 * t), 0.01 * std::cos(t));
    const Rendered rendered = render(camera, cMo, shape);
    if (!rendered.inside) continue;
    ++poses;
    const auto exact_moments = test::image_polygon_moments(cMo, shape);
    const auto measured_moments = engine.compute(rendered.image, {127, ObjectPolarity::bright});
    for (const auto& config : configs) {
      const auto ref = make_feature_reference(ref_moments, 0.5, config);
      REQUIRE(ref.status == FeatureStatus::ok);
      const auto exact = compute_features(exact_moments, config, ref.reference);
      const auto measured = compute_features(measured_moments, config, ref.reference);
      REQUIRE(exact.status == FeatureStatus::ok);
      REQUIRE(measured.status == FeatureStatus::ok);
      INFO("pose " << t << " " << invariant_name(config.first) << "," << invariant_name(config.second)
                   << "\n exact    " << exact.s.transpose() << "\n measured " << measured.s.transpose());
      for (int k : {kXn, kYn, kAn}) CHECK(std::abs(measured.s(k) - exact.s(k)) < 1e-3 * std::max(std::abs(exact.s(k)), 0.1));
      CHECK(std::abs(measured.s(kAlpha) - exact.s(kAlpha)) < 1e-2);
      for (int k : {kR1, kR2}) {
        const double relative = std::abs(measured.s(k) - exact.s(k)) / std::max(std::abs(exact.s(k)), 0.1);
        CHECK(relative < 5e-2);
        invariant_errors.push_back(relative);
      }
    }
  }
  CHECK(poses >= 20);
  CHECK(median(invariant_errors) < 5e-3);
}

TEST_CASE("staircase_error_shrinks_faster_than_the_pixel_size", "[host][features]") {
  // Resolution ×4 (same field of view): a boundary bias would shrink the relative area error 4×,
  // unbiased staircase noise about 4^1.5 = 8×. Summed over six generic poses to average the noise.
  const auto shape = test::complex_shape();
  auto area_error = [&](int scale) {
    CameraIntrinsics camera;
    camera.px = camera.py = 600.0 * scale;
    camera.width = 640 * scale;
    camera.height = 480 * scale;
    camera.u0 = (camera.width - 1) / 2.0;
    camera.v0 = (camera.height - 1) / 2.0;
    const DenseMomentEngine engine(camera);
    double sum = 0.0;
    for (int t = 0; t < 6; ++t) {
      const Pose<double> cMo = test::camera_pose(0.4, Eigen::Vector3d(0.3 * std::sin(t), -0.2 * std::cos(t), 0.9 * t), 0.0, 0.0);
      const double exact = test::image_polygon_moments(cMo, shape).m[0];
      const double measured = engine.compute(render(camera, cMo, shape).image, {127, ObjectPolarity::bright}).m[0];
      sum += std::abs(measured - exact) / exact;
    }
    return sum;
  };
  const double coarse = area_error(1), fine = area_error(4);
  INFO("relative area error, 640x480: " << coarse / 6 << ", 2560x1920: " << fine / 6);
  CHECK(coarse / fine > 5.0);
}
