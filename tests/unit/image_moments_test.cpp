// From pixels to normalised moments: tracked points seen through a distorting lens give, after
// undistortion, the moments of the ideal pinhole projection; without distortion the dense path is
// exactly the engine's.
#include <catch2/catch.hpp>

#include <opencv2/calib3d.hpp>

#include "planar_scene.hpp"
#include "vservo/host/image_moments.hpp"
#include "vservo/sim/polygon_rasterizer.hpp"

using namespace vservo;

TEST_CASE("pixel_point_moments_undo_lens_distortion", "[host][moments]") {
  CameraIntrinsics camera;
  camera.distortion = {-0.21, 0.08, 0.001, -0.0005, 0.0};
  std::mt19937 rng(73);
  const auto object = test::random_points(rng, 40, 0.12);
  const Pose<double> cMo = test::camera_pose(0.5, Eigen::Vector3d(0.2, -0.1, 0.4), 0.03, -0.02);
  const test::ImagePoints ideal = test::project(cMo, object);

  // Distorted pixels of the ideal normalised points, by OpenCV's own lens model.
  std::vector<cv::Point3d> rays;
  for (std::size_t k = 0; k < ideal.x.size(); ++k) rays.emplace_back(ideal.x[k], ideal.y[k], 1.0);
  std::vector<cv::Point2d> pixels;
  cv::projectPoints(rays, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), cv::Mat(camera.camera_matrix()),
                    cv::Mat(camera.distortion), pixels);

  const MomentSet<double> measured = pixel_point_moments(pixels, camera);
  const MomentSet<double> expected = point_moments(ideal.x.data(), ideal.y.data(), ideal.x.size());
  CHECK(measured.kind == MomentKind::discrete);
  // cv::undistortPoints iterates to about 1e-8 in normalised coordinates (its default criteria).
  for_each_moment(kMaxMomentOrder, [&](int i, int j, int index) {
    INFO("m" << i << j);
    const auto q = static_cast<std::size_t>(index);
    CHECK(std::abs(measured.m[q] - expected.m[q]) < 1e-6 * std::max(1.0, std::abs(expected.m[q])));
  });
  // And the distortion matters: ignoring it moves the moments far more than that.
  CameraIntrinsics pinhole = camera;
  pinhole.distortion.clear();
  CHECK(std::abs(pixel_point_moments(pixels, pinhole).m[moment_index(2, 0)] - expected.m[moment_index(2, 0)]) > 1e-3);
}

TEST_CASE("image_dense_moments_without_distortion_are_the_engines", "[host][moments]") {
  const CameraIntrinsics camera;
  cv::Mat gray(camera.height, camera.width, CV_8UC1, cv::Scalar(10));
  sim::rasterize_polygon(gray, {{100.3, 80.2}, {400.7, 120.9}, {250.1, 390.4}}, 200);
  const Binarization b{100, ObjectPolarity::bright};
  const MomentSet<double> direct = DenseMomentEngine(camera).compute(gray, b);
  const MomentSet<double> via = image_dense_moments(gray, camera, b);
  for (std::size_t k = 0; k < direct.m.size(); ++k) CHECK(via.m[k] == direct.m[k]);
}
