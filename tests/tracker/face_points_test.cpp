// Face points on a rendered, richly textured box of sim/scene with its true poses: detected inside the
// visible faces, back-projected onto them, and tracked by KLT where the model says they are.
#include <algorithm>
#include <cmath>

#include <catch2/catch.hpp>

#include "scene_sequence.hpp"
#include "vservo/tracker/face_points.hpp"
#include "vservo/tracker/visible_edges.hpp"

using namespace vservo;
using namespace vservo::tracker;

namespace {

sim::scene::SequenceOptions still_box() {
  sim::scene::SequenceOptions options;
  options.frames = 12;
  options.occlusion = false;
  options.lighting = false;
  options.rich_texture = true;
  return options;
}

double reprojection_px(const FacePoint& p, const Pose<double>& cMo, const CameraIntrinsics& camera) {
  const Eigen::Vector3d c = cMo * p.point_o;
  return std::hypot(camera.u0 + camera.px * c.x() / c.z() - p.pixel.x, camera.v0 + camera.py * c.y() / c.z() - p.pixel.y);
}

}  // namespace

TEST_CASE("face_points_are_detected_on_visible_faces_and_lie_on_their_plane_under_their_pixel") {
  const sim::scene::SequenceGenerator generator(still_box());
  const CameraIntrinsics camera = test::scene_camera(generator);
  const ModelGeometry geometry = build_model_geometry(test::scene_model(generator));
  TrackerParameters parameters;
  const Pose<double> cMo = generator.pose(0);
  std::vector<bool> visible;
  update_face_visibility(geometry, cMo, parameters, visible);
  FacePoints points(geometry, camera, parameters);
  points.refresh(generator.render(0).image, visible, cMo);
  REQUIRE(points.points().size() >= static_cast<std::size_t>(parameters.min_face_points));
  for (const FacePoint& p : points.points()) {
    const ModelFace& face = geometry.faces[static_cast<std::size_t>(p.face)];
    REQUIRE(visible[static_cast<std::size_t>(p.face)]);
    REQUIRE(std::abs(face.normal.dot(p.point_o - face.centroid)) < 1e-9);
    REQUIRE(reprojection_px(p, cMo, camera) < 1e-6);
  }
}

// The tracker anchors its points again at every frame (FacePoints::reanchor): what it relies on
// is one frame's motion, measured here from the true poses.
TEST_CASE("face_points_tracked_by_klt_over_one_frame_land_on_the_image_of_their_model_point") {
  const sim::scene::SequenceGenerator generator(still_box());
  const CameraIntrinsics camera = test::scene_camera(generator);
  const ModelGeometry geometry = build_model_geometry(test::scene_model(generator));
  TrackerParameters parameters;
  std::vector<bool> visible;
  update_face_visibility(geometry, generator.pose(0), parameters, visible);
  FacePoints points(geometry, camera, parameters);
  cv::Mat1b previous = generator.render(0).image;
  points.refresh(previous, visible, generator.pose(0));
  const std::size_t detected = points.points().size();
  std::vector<double> errors;
  for (int k = 1; k < generator.options().frames; ++k) {
    const cv::Mat1b next = generator.render(k).image;
    points.track(previous, next);
    for (const FacePoint& p : points.points()) errors.push_back(reprojection_px(p, generator.pose(k), camera));
    points.reanchor(generator.pose(k));
    previous = next;
  }
  std::sort(errors.begin(), errors.end());
  const double median = errors[errors.size() / 2];
  const double p95 = errors[errors.size() * 95 / 100];
  INFO("median " << median << " px, 95th percentile " << p95 << " px, worst " << errors.back() << " px, "
                 << points.points().size() << " of " << detected << " points left");
  // Measured: median 0.062 px, worst 0.74 px (noise σ = 2 grey levels on the 15 px windows).
  CHECK(median < 0.1);
  CHECK(p95 < 0.3);
  CHECK(errors.back() < 1.0);
  CHECK(points.points().size() >= detected * 3 / 4);
}
