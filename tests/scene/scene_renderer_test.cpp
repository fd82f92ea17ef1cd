// The renderer's geometry: antialiased area, edge position, depth order, cylinder limbs.
#include <catch2/catch.hpp>

#include <cmath>

#include "vservo/sim/scene/model_renderer.hpp"

using namespace vservo::sim::scene;

namespace {

constexpr float kFaceGrey = 200.0f;

// A square of side `side` in the object plane z = 0, counter-clockwise seen from −z (where the
// camera is for the poses below), so it faces the camera.
ObjectModel square_model(double side, double z = 0.0) {
  ObjectModel m;
  const double h = side / 2.0;
  m.points = {{-h, -h, z}, {-h, h, z}, {h, h, z}, {h, -h, z}};
  m.faces.push_back(ModelFace{{0, 1, 2, 3}});
  return m;
}

vservo::Pose<double> square_pose() {
  vservo::Pose<double> cMo = vservo::Pose<double>::Identity();
  cMo.linear() = vservo::rotation_exp(Eigen::Vector3d(0.0, 0.0, 0.3));  // edges tilted by 17°
  cMo.translation() = Eigen::Vector3d(0.0031, -0.0017, 0.5);
  return cMo;
}

RenderResult render_square(const ObjectModel& model, const vservo::Pose<double>& cMo) {
  const ModelAppearance look = uniform_appearance(model, kFaceGrey);
  SceneView view;
  view.model = &model;
  view.appearance = &look;
  view.cMo = cMo;
  return ModelRenderer(PinholeCamera{}).render(view);
}

std::vector<Eigen::Vector2d> projected_corners(const ObjectModel& m, const vservo::Pose<double>& cMo) {
  std::vector<Eigen::Vector2d> c;
  for (const auto& p : m.points) c.push_back(PinholeCamera{}.project(cMo * p));
  return c;
}

double shoelace_area(const std::vector<Eigen::Vector2d>& p) {
  double a = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto& q = p[i];
    const auto& r = p[(i + 1) % p.size()];
    a += q.x() * r.y() - r.x() * q.y();
  }
  return std::abs(a) / 2.0;
}

}  // namespace

TEST_CASE("render_square_area_matches_its_projection") {
  const ObjectModel m = square_model(0.1);
  const RenderResult r = render_square(m, square_pose());
  const float inside = r.image(240, 320);  // the uniform face's radiance (albedo × shading)
  REQUIRE(inside > 0.0f);
  const double coverage = cv::sum(r.image)[0] / inside;
  const std::vector<Eigen::Vector2d> corners = projected_corners(m, square_pose());
  const double exact = shoelace_area(corners);
  // Each edge pixel's coverage is a 34-sample lattice estimate, off by at most ~1/34 of a pixel
  // (the lattice's discrepancy for half-planes); the ~4 × 120 edge pixels would give at most
  // ~14 px² even if every error had the same sign; they alternate, so expect far less.
  const double perimeter = 4.0 * (corners[0] - corners[1]).norm();
  CHECK(std::abs(coverage - exact) < perimeter / 34.0);
  CHECK(std::abs(coverage - exact) / exact < 1e-4);
}

TEST_CASE("render_edge_found_by_gradient_centroid_lies_on_projected_edge") {
  const ObjectModel m = square_model(0.1);
  const RenderResult r = render_square(m, square_pose());
  const std::vector<Eigen::Vector2d> c = projected_corners(m, square_pose());
  // The edge from corner 0 to corner 1, the left side of the square in the image.
  const Eigen::Vector2d a = c[0], b = c[1];
  const double v_lo = std::min(a.y(), b.y()) + 3.0, v_hi = std::max(a.y(), b.y()) - 3.0;
  double sum_error = 0.0, max_error = 0.0;
  int rows = 0;
  for (int v = static_cast<int>(std::ceil(v_lo)); v <= static_cast<int>(std::floor(v_hi)); ++v) {
    // The area-averaged row crosses the edge where the edge meets the row's centre line.
    const double u_edge = a.x() + (v - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
    const int u_start = static_cast<int>(std::floor(u_edge)) - 4;
    // Gradient centroid: Σ (u + ½) g(u + ½) / Σ g, with g(u + ½) = I(u + 1) − I(u); exact for an
    // area-sampled step.
    double moment = 0.0, mass = 0.0;
    for (int u = u_start; u < u_start + 9; ++u) {
      const double g = std::abs(static_cast<double>(r.image(v, u + 1)) - r.image(v, u));
      moment += (u + 0.5) * g;
      mass += g;
    }
    const double error = std::abs(moment / mass - u_edge);
    sum_error += error;
    max_error = std::max(max_error, error);
    ++rows;
  }
  REQUIRE(rows > 50);
  INFO("mean " << sum_error / rows << " px, max " << max_error << " px over " << rows << " rows");
  CHECK(max_error < 0.05);
  CHECK(sum_error / rows < 0.02);
}

TEST_CASE("render_face_behind_another_does_not_show") {
  // A 4 cm square 0.1 m in front of a 10 cm one, the near one listed first or last.
  for (bool near_first : {true, false}) {
    ObjectModel m;
    const ObjectModel near_face = square_model(0.04, -0.1), far_face = square_model(0.1, 0.0);
    const ObjectModel& first = near_first ? near_face : far_face;
    const ObjectModel& second = near_first ? far_face : near_face;
    m.points = first.points;
    m.points.insert(m.points.end(), second.points.begin(), second.points.end());
    m.faces = {ModelFace{{0, 1, 2, 3}}, ModelFace{{4, 5, 6, 7}}};
    ModelAppearance look = uniform_appearance(m, 0.0f);
    look.faces[near_first ? 0 : 1] = Texture(cv::Mat1f(2, 2, 100.0f), 1.0, 1.0);
    look.faces[near_first ? 1 : 0] = Texture(cv::Mat1f(2, 2, 220.0f), 1.0, 1.0);
    SceneView view;
    view.model = &m;
    view.appearance = &look;
    view.cMo = vservo::Pose<double>::Identity();
    view.cMo.translation() = Eigen::Vector3d(0.0, 0.0, 0.5);
    const RenderResult r = ModelRenderer(PinholeCamera{}).render(view);
    const float centre = r.image(240, 320), outer = r.image(240, 320 + 45);  // 45 px: only the far face
    CHECK(centre < 0.6f * outer);                       // the near, darker face is the one seen
    CHECK(centre == Approx(outer * 100.0 / 220.0).epsilon(1e-5));  // same shading, albedo ratio
  }
}

TEST_CASE("render_cylinder_limbs_at_their_exact_projection") {
  // A vertical cylinder (axis along the camera's y) of radius r at depth D: its limbs are the
  // tangent rays, at x = ± r / √(D² − r²) in normalised coordinates.
  const double radius = 0.03, depth = 0.5;
  ObjectModel m;
  m.points = {{0.0, -0.08, 0.0}, {0.0, 0.08, 0.0}};
  m.cylinders.push_back(ModelCylinder{0, 1, radius});
  const ModelAppearance look = uniform_appearance(m, kFaceGrey);
  SceneView view;
  view.model = &m;
  view.appearance = &look;
  view.cMo = vservo::Pose<double>::Identity();
  view.cMo.translation() = Eigen::Vector3d(0.0, 0.0, depth);
  // The side's Lambert shading changes fast near the limbs, so coverage cannot be read from grey
  // levels there; count the pixel centres the rays find on the cylinder instead.
  const std::vector<cv::Point> silhouette = ModelRenderer(PinholeCamera{}).silhouette(m, view.cMo);
  const double half_width = 600.0 * radius / std::sqrt(depth * depth - radius * radius);
  int row_pixels = 0;
  for (const auto& p : silhouette) row_pixels += p.y == 240 ? 1 : 0;
  // Pixel centres inside (−w, w) around u0 = 319.5: an integer count within one pixel of 2w.
  CHECK(std::abs(row_pixels - 2.0 * half_width) <= 1.0);
  const RenderResult r = ModelRenderer(PinholeCamera{}).render(view);
  CHECK(r.object_pixels > 0);
  CHECK(r.image(240, 319) > 0.0f);
  CHECK(r.image(240, static_cast<int>(319.5 + half_width + 2.0)) == 0.0f);
}
