// Visibility of model edges: back faces, hysteresis, clipping and hidden parts.
#include <cmath>

#include <catch2/catch.hpp>

#include "rendered_box.hpp"
#include "vservo/tracker/visible_edges.hpp"

using namespace vservo;
using namespace vservo::tracker;

namespace {

constexpr double kPi = 3.14159265358979323846;

std::size_t visible_edge_count(const ModelGeometry& g, const Pose<double>& cMo, const TrackerParameters& p) {
  std::vector<bool> faces;
  update_face_visibility(g, cMo, p, faces);
  return visible_segments(g, faces, cMo, test::test_camera(), p, 0.0).size();
}

// A square face in the plane z = depth of the object frame, facing the camera at the origin.
void add_square(CaoModel& m, double half, double depth) {
  const int base = static_cast<int>(m.points.size());
  m.points.push_back({-half, -half, depth});
  m.points.push_back({-half, half, depth});
  m.points.push_back({half, half, depth});
  m.points.push_back({half, -half, depth});
  m.faces.push_back({{base, base + 1, base + 2, base + 3}, {}, ""});
}

}  // namespace

TEST_CASE("box_facing_the_camera_shows_one_face_and_four_edges") {
  const ModelGeometry g = build_model_geometry(test::box_model(0.1, 0.1, 0.1));
  REQUIRE(g.edges.size() == 12);
  for (const ModelEdge& e : g.edges) REQUIRE(e.faces.size() == 2);
  REQUIRE(visible_edge_count(g, test::make_pose(0, 0, 0.5, 0, 0, 0), TrackerParameters{}) == 4);
}

TEST_CASE("box_seen_from_a_corner_shows_three_faces_and_nine_edges") {
  const ModelGeometry g = build_model_geometry(test::box_model(0.1, 0.1, 0.1));
  REQUIRE(visible_edge_count(g, test::make_pose(0, 0, 0.5, 0.6, 0.6, 0), TrackerParameters{}) == 9);
}

TEST_CASE("face_visibility_has_hysteresis_between_appear_and_disappear_angles") {
  const ModelGeometry g = build_model_geometry(test::box_model(0.1, 0.1, 0.1));
  TrackerParameters p;
  p.angle_appear_deg = 65.0;
  p.angle_disappear_deg = 75.0;
  // Turn the box about y by 65°: face 0 is then seen at about 70° (the ray to its centre adds ~5°).
  Pose<double> cMo = test::make_pose(0, 0, 0.5, 0, 65.0 * kPi / 180.0, 0);
  const double angle = face_view_angle(g.faces[0], cMo) * 180.0 / kPi;
  REQUIRE(angle > 65.0);
  REQUIRE(angle < 75.0);
  std::vector<bool> hidden_before(g.faces.size(), false), visible_before(g.faces.size(), true);
  update_face_visibility(g, cMo, p, hidden_before);
  update_face_visibility(g, cMo, p, visible_before);
  REQUIRE_FALSE(hidden_before[0]);  // has not reached the appear angle yet
  REQUIRE(visible_before[0]);       // has not passed the disappear angle yet
}

TEST_CASE("near_clipping_cuts_an_edge_at_the_near_plane") {
  const ModelGeometry g = build_model_geometry(test::box_model(0.1, 0.1, 0.4));
  TrackerParameters p;
  p.near_clip = 0.1;
  // Box 0.4 m deep from z = 0.05 to 0.45 in the camera, seen off-axis so its long edges show.
  const Pose<double> cMo = test::make_pose(0.08, 0.0, 0.25, 0, 0, 0);
  std::vector<bool> faces(g.faces.size(), true);
  const auto segments = visible_segments(g, faces, cMo, test::test_camera(), p, -1e9);
  bool clipped = false;
  for (const auto& s : segments) {
    const ModelEdge& e = g.edges[static_cast<std::size_t>(s.edge)];
    const Eigen::Vector3d a = cMo * e.first, b = cMo * e.second;
    const double z0 = (a + s.t0 * (b - a)).z(), z1 = (a + s.t1 * (b - a)).z();
    REQUIRE(std::min(z0, z1) >= p.near_clip - 1e-12);
    if (std::abs(std::min(z0, z1) - p.near_clip) < 1e-9) clipped = true;
  }
  REQUIRE(clipped);
}

TEST_CASE("image_clipping_keeps_projected_segments_inside_the_margin") {
  const ModelGeometry g = build_model_geometry(test::box_model(0.3, 0.3, 0.3));
  const Pose<double> cMo = test::make_pose(0.12, 0.05, 0.6, 0.4, 0.5, 0.1);  // partly out of view
  const CameraIntrinsics camera = test::test_camera();
  TrackerParameters p;
  std::vector<bool> faces;
  update_face_visibility(g, cMo, p, faces);
  const double margin = 10.0;
  const auto segments = visible_segments(g, faces, cMo, camera, p, margin);
  REQUIRE_FALSE(segments.empty());
  bool any_clipped = false;
  for (const auto& s : segments) {
    const ModelEdge& e = g.edges[static_cast<std::size_t>(s.edge)];
    const Eigen::Vector3d a = cMo * e.first, b = cMo * e.second;
    for (double t : {s.t0, s.t1}) {
      const Eigen::Vector3d q = a + t * (b - a);
      const double u = camera.u0 + camera.px * q.x() / q.z(), v = camera.v0 + camera.py * q.y() / q.z();
      REQUIRE(u >= margin - 1e-6);
      REQUIRE(u <= camera.width - 1 - margin + 1e-6);
      REQUIRE(v >= margin - 1e-6);
      REQUIRE(v <= camera.height - 1 - margin + 1e-6);
    }
    any_clipped = any_clipped || s.t0 > 0.0 || s.t1 < 1.0;
  }
  REQUIRE(any_clipped);
}

TEST_CASE("edges_behind_a_nearer_face_are_hidden") {
  CaoModel m;
  add_square(m, 0.05, 0.0);   // front square, 5 cm half-side
  add_square(m, 0.10, 0.1);   // rear square, 10 cm half-side, 10 cm behind
  const ModelGeometry g = build_model_geometry(m);
  const Pose<double> cMo = test::make_pose(0.02, 0.0, 0.5, 0, 0, 0);
  const auto faces = faces_in_camera(g, cMo);
  for (const ModelEdge& edge : g.edges) {
    for (double t = 0.05; t < 1.0; t += 0.1) {
      const Eigen::Vector3d p_o = edge.first + t * (edge.second - edge.first);
      const Eigen::Vector3d p_c = cMo * p_o;
      // Behind the front square exactly when the ray to p_c meets z = 0.5 (object z = 0) within it.
      const Eigen::Vector3d hit = p_c * (0.5 / p_c.z()) - cMo.translation();
      const bool behind = p_o.z() > 0.05 && std::abs(hit.x()) < 0.05 && std::abs(hit.y()) < 0.05;
      CAPTURE(p_o.transpose(), hit.transpose());
      REQUIRE(point_is_hidden(faces, edge, p_c) == behind);
    }
  }
}
