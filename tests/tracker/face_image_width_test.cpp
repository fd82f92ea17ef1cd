// Faces seen nearly edge-on: their image width against the closed form of a face whose plane
// passes δ beside the optical centre, and the rule that hides a face thinner than a pixel although
// the back-face test still sees it — in visible_edges and in the tracker's own visibility.
#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include <catch2/catch.hpp>

#include "rendered_box.hpp"
#include "vservo/tracker/edge_tracker.hpp"
#include "vservo/tracker/face_image_width.hpp"
#include "vservo/tracker/visible_edges.hpp"

using namespace vservo;
using namespace vservo::tracker;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr std::size_t kPlusX = 4;  // box_model's face x = +sx/2 (loop 1 2 6 5)

// A 0.1 m cube 0.5 m in front of the camera, moved left so that the plane of its +x face passes
// `delta` metres to the left of the optical centre: the face is seen from its outer side, at a
// view angle just below 90°, its image between the columns of x = −δ at z = 0.45 and z = 0.55.
Pose<double> cube_with_plus_x_face_beside_the_camera(double delta) {
  return test::make_pose(-0.05 - delta, 0.0, 0.5, 0.0, 0.0, 0.0);
}

// Both of the face's sides along z project to image columns u = u0 − f δ / z: the image is a
// trapezoid between the columns of z = 0.45 and z = 0.55, f δ (1/0.45 − 1/0.55) wide.
double closed_form_width_px(double delta) { return 600.0 * delta * (1.0 / 0.45 - 1.0 / 0.55); }

}  // namespace

TEST_CASE("face_image_width_matches_the_closed_form_of_a_face_seen_edge_on") {
  const ModelGeometry g = build_model_geometry(test::box_model(0.1, 0.1, 0.1));
  const CameraIntrinsics camera = test::test_camera();
  for (double delta : {0.0005, 0.001, 0.01}) {
    const Pose<double> cMo = cube_with_plus_x_face_beside_the_camera(delta);
    REQUIRE(face_view_angle(g.faces[kPlusX], cMo) < kPi / 2);  // the back-face test sees it
    // Same arithmetic up to rounding: 1e-9 px on widths of 0.1–2.4 px.
    CHECK(face_image_width(g.faces[kPlusX], cMo, camera) == Approx(closed_form_width_px(delta)).margin(1e-9));
  }
  // The face toward the camera (z = −0.05, 0.1 m at 0.45 m): a 133.3 px square, to rounding.
  const std::size_t front = 0;
  CHECK(face_image_width(g.faces[front], cube_with_plus_x_face_beside_the_camera(0.001), camera) ==
        Approx(600.0 * 0.1 / 0.45).margin(1e-9));
}

TEST_CASE("face_image_width_is_infinite_for_a_face_reaching_behind_the_camera") {
  const ModelGeometry g = build_model_geometry(test::box_model(0.1, 0.1, 1.0));
  const Pose<double> cMo = test::make_pose(-0.06, 0.0, 0.3, 0.0, 0.0, 0.0);  // the box spans z −0.2 to 0.8
  CHECK(face_image_width(g.faces[kPlusX], cMo, test::test_camera()) == std::numeric_limits<double>::infinity());
}

TEST_CASE("a_face_thinner_than_a_pixel_is_hidden_although_it_faces_the_camera") {
  const ModelGeometry g = build_model_geometry(test::box_model(0.1, 0.1, 0.1));
  const CameraIntrinsics camera = test::test_camera();
  const TrackerParameters p;
  for (const auto& [delta, seen] : {std::pair{0.001, false}, std::pair{0.01, true}}) {  // 0.24 px, 2.4 px
    const Pose<double> cMo = cube_with_plus_x_face_beside_the_camera(delta);
    std::vector<bool> faces;
    update_face_visibility(g, cMo, p, faces);
    REQUIRE(faces[kPlusX]);
    hide_thin_faces(g, cMo, camera, kMinFaceWidthPx, faces);
    CHECK(faces[kPlusX] == seen);
    CHECK(faces[0]);  // the front face stays
    // The front face's 4 edges, plus the 3 the thin face alone makes visible when it is kept.
    CHECK(visible_segments(g, faces, cMo, camera, p, 0.0).size() == (seen ? 7U : 4U));
  }
}

TEST_CASE("tracker_does_not_track_the_edges_of_a_face_thinner_than_a_pixel") {
  const CaoModel model = test::box_model(0.1, 0.1, 0.1);
  const CameraIntrinsics camera = test::test_camera();
  EdgeTracker tracker(model, camera, TrackerParameters{});
  const Pose<double> truth = cube_with_plus_x_face_beside_the_camera(0.001);  // the +x face 0.24 px wide
  tracker.initialise(truth);
  const FrameQuality q = tracker.track(test::render_model(model, truth, camera));
  REQUIRE(q.status == TrackingStatus::ok);
  CHECK_FALSE(tracker.face_visibility()[kPlusX]);
  // No site on an edge of that face but the one it shares with the front face (face 0).
  for (const TrackedSite& s : tracker.sites()) {
    const ModelEdge& e = tracker.geometry().edges[static_cast<std::size_t>(s.edge)];
    const bool on_thin_face = std::find(e.faces.begin(), e.faces.end(), static_cast<int>(kPlusX)) != e.faces.end();
    const bool on_front = std::find(e.faces.begin(), e.faces.end(), 0) != e.faces.end();
    CHECK((!on_thin_face || on_front));
  }
}
