// The host's measurements behind the Measurement interface: discrete moments need the whole point
// set (a subset is another object), dense moments need an image and equal those of the image
// alone, and the pose of a .cao model follows the simulated camera of that model along its
// trajectory within the edge tracker's accuracy.
#include <cmath>

#include <catch2/catch.hpp>

#include "vservo/host/image_moments.hpp"
#include "vservo/measurement/dense_moment_measurement.hpp"
#include "vservo/measurement/model_pose_measurement.hpp"
#include "vservo/measurement/point_moment_measurement.hpp"
#include "vservo/sim/scene/cao_writer.hpp"
#include "vservo/sim/scene/scene_camera.hpp"
#include "vservo/sim/scene/trajectory.hpp"
#include "vservo/tracker/cao_model.hpp"

using namespace vservo;

TEST_CASE("point_moments_are_valid_only_for_the_whole_point_set") {
  const CameraIntrinsics camera;
  measurement::PointMomentMeasurement points(camera, 4);
  source::Frame frame;
  frame.points = {{300, 200}, {340, 205}, {335, 260}, {298, 250}};
  const measurement::Observation whole = points.measure(frame);
  CHECK(whole.valid);
  CHECK(whole.kind == measurement::ObservationKind::moments);
  const MomentSet<double> expected = pixel_point_moments(frame.points, camera);
  for (std::size_t k = 0; k < expected.m.size(); ++k) CHECK(whole.moments.m[k] == expected.m[k]);
  frame.points.pop_back();
  CHECK_FALSE(points.measure(frame).valid);
  frame.points.clear();
  CHECK_FALSE(points.measure(frame).valid);
}

TEST_CASE("dense_moments_need_an_image_and_equal_the_moments_of_the_image") {
  const CameraIntrinsics camera;
  measurement::BinarizationSettings binary;  // a fixed threshold: Otsu's splits even a uniform image
  binary.graded = false;
  binary.otsu = false;
  binary.threshold = 127;
  measurement::DenseMomentMeasurement dense(camera, binary);
  source::Frame frame;
  CHECK_FALSE(dense.measure(frame).valid);  // no image
  frame.image = cv::Mat1b(camera.height, camera.width, uchar{30});
  CHECK_FALSE(dense.measure(frame).valid);  // no object
  frame.image(cv::Rect(300, 200, 40, 20)).setTo(220);
  const measurement::Observation o = dense.measure(frame);
  REQUIRE(o.valid);
  // 40 × 20 pixels of 1/(px·py) each, centred on (319.5, 209.5).
  CHECK(o.moments(0, 0) == Approx(800.0 / (600.0 * 600.0)).epsilon(1e-12));
  CHECK(o.moments(1, 0) / o.moments(0, 0) == Approx(0.0).margin(1e-12));
  CHECK(o.moments(0, 1) / o.moments(0, 0) == Approx((209.5 - 239.5) / 600.0).epsilon(1e-12));
  CHECK(o.threshold == 127);
}

TEST_CASE("model_pose_follows_the_simulated_camera_of_the_model") {
  sim::scene::SceneCameraOptions options;
  options.object = sim::scene::SceneObject::box;
  sim::scene::SceneCamera camera(options, {});
  const tracker::CaoLoadResult model = tracker::load_cao(sim::scene::to_cao(camera.model()));
  REQUIRE(model.model);
  CameraIntrinsics intrinsics;
  intrinsics.px = options.camera.px;
  intrinsics.py = options.camera.py;
  intrinsics.u0 = options.camera.u0;
  intrinsics.v0 = options.camera.v0;
  const Pose<double> start = sim::scene::object_trajectory(options.object, 0.0);
  measurement::ModelPoseMeasurement pose(*model.model, intrinsics, tracker::TrackerParameters{}, start);
  double worst_mm = 0.0, worst_deg = 0.0;
  for (int k = 0; k < 20; ++k) {
    const Pose<double> truth = sim::scene::object_trajectory(options.object, k / sim::scene::kFrameRate);
    const measurement::Observation o = pose.measure(camera.frame_at(truth, k));
    INFO("frame " << k);
    REQUIRE(o.valid);
    CHECK(o.kind == measurement::ObservationKind::pose);
    CHECK(o.inlier_ratio > 0.5);
    const Pose<double> error = truth * o.cMo.inverse();
    worst_mm = std::max(worst_mm, 1e3 * error.translation().norm());
    worst_deg = std::max(worst_deg, theta_u(Eigen::Matrix3d(error.linear())).norm() * 180.0 / M_PI);
  }
  INFO("worst " << worst_mm << " mm, " << worst_deg << " deg");
  // The tracker's bound on these sequences without occlusion (docs/tracker.md): 5 mm, 1.5°.
  CHECK(worst_mm < 5.0);
  CHECK(worst_deg < 1.5);
}
