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
  // Pixels crossed by one edge are split exactly; only the few pixels at each corner, crossed by
  // two edges, are estimated by the 34-sample lattice, each off by ≲ 1/34 px² — say ≤ 3 pixels per
  // corner: 12/34 ≈ 0.35 px² at most, of 14 400 px².
  INFO("rendered " << coverage << " px², projected " << exact << " px²");
  CHECK(std::abs(coverage - exact) < 0.35);
}

TEST_CASE("render_edge_found_by_gradient_fit_lies_on_projected_edge") {
  // The square turned by several angles, among them 0.55 rad, the direction of the sample
  // lattice's rows (slope 21/34), where an unrotated lattice errs coherently along the edge.
  for (double angle : {0.1, 0.3, 0.55, 0.8}) {
    const ObjectModel m = square_model(0.1);
    vservo::Pose<double> cMo = square_pose();
    cMo.linear() = vservo::rotation_exp(Eigen::Vector3d(0.0, 0.0, angle));
    const RenderResult r = render_square(m, cMo);
    const std::vector<Eigen::Vector2d> c = projected_corners(m, cMo);
    // The edge from corner 0 to corner 1 (the left side of the square, steeper than 45°).
    const Eigen::Vector2d a = c[0], b = c[1];
    const auto edge_u = [&](double v) { return a.x() + (v - a.y()) * (b.x() - a.x()) / (b.y() - a.y()); };
    std::vector<double> vs, errors;
    for (int v = static_cast<int>(std::ceil(std::min(a.y(), b.y()) + 3.0));
         v <= static_cast<int>(std::floor(std::max(a.y(), b.y()) - 3.0)); ++v) {
      // Gradient centroid along the row: Σ (u + ½) g(u + ½) / Σ g with g(u + ½) = |I(u + 1) − I(u)|;
      // for an area-sampled straight edge it is exactly where the edge crosses the row's centre line.
      const int u_start = static_cast<int>(std::floor(edge_u(v))) - 4;
      double moment = 0.0, mass = 0.0;
      for (int u = u_start; u < u_start + 9; ++u) {
        const double g = std::abs(static_cast<double>(r.image(v, u + 1)) - r.image(v, u));
        moment += (u + 0.5) * g;
        mass += g;
      }
      vs.push_back(v);
      errors.push_back(moment / mass - edge_u(v));
    }
    REQUIRE(vs.size() > 50);
    // Least-squares line through the measured errors: the fitted edge's offset at both ends.
    const double n = static_cast<double>(vs.size());
    double sv = 0.0, se = 0.0, svv = 0.0, sve = 0.0, abs_sum = 0.0;
    for (std::size_t i = 0; i < vs.size(); ++i) {
      sv += vs[i];
      se += errors[i];
      svv += vs[i] * vs[i];
      sve += vs[i] * errors[i];
      abs_sum += std::abs(errors[i]);
    }
    const double slope = (n * sve - sv * se) / (n * svv - sv * sv), offset = (se - slope * sv) / n;
    const double end_first = offset + slope * vs.front(), end_last = offset + slope * vs.back();
    INFO("angle " << angle << ": fitted edge off by " << end_first << " and " << end_last
                  << " px at its ends, mean |row error| " << abs_sum / n << " px");
    // Pixels crossed by a single edge are split analytically, so what is left is float rounding
    // (grey levels in float: ~1e-5 of a grey level of 200, i.e. ~1e-7 px); 1e-3 px leaves room
    // for other compilers and still proves the edge sits where the model puts it.
    CHECK(std::abs(end_first) < 1e-3);
    CHECK(std::abs(end_last) < 1e-3);
    CHECK(abs_sum / n < 1e-3);
  }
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
  // A cylinder with its axis along the camera's y, centred at (X0, ·, D): its limbs are the rays
  // tangent to the circle of radius r about (X0, D) in the xz-plane, at angles atan2(X0, D) ±
  // asin(r/ρ) from the optical axis (ρ = √(X0² + D²)) — vertical lines u = u0 + f tan(angle).
  const double radius = 0.03, depth = 0.5, x0 = 0.0123;
  ObjectModel m;
  m.points = {{0.0, -0.08, 0.0}, {0.0, 0.08, 0.0}};
  m.cylinders.push_back(ModelCylinder{0, 1, radius});
  const ModelAppearance look = uniform_appearance(m, kFaceGrey);
  const PinholeCamera camera;
  SceneView view;
  view.model = &m;
  view.appearance = &look;
  view.cMo = vservo::Pose<double>::Identity();
  view.cMo.translation() = Eigen::Vector3d(x0, 0.0, depth);
  // The side's Lambert shading changes fast near the limbs, so coverage cannot be read from one
  // image; over two uniform backgrounds 0 and 100, a pixel of coverage c reads c S and
  // c S + (1 − c) 100, whatever its radiance S.
  const cv::Mat1f dark(camera.height, camera.width, 0.0f), light(camera.height, camera.width, 100.0f);
  view.background = &dark;
  const RenderResult on_dark = ModelRenderer(camera).render(view);
  view.background = &light;
  const RenderResult on_light = ModelRenderer(camera).render(view);
  const double rho = std::hypot(x0, depth), centre = std::atan2(x0, depth), spread = std::asin(radius / rho);
  for (int side : {-1, 1}) {
    const double limb_u = camera.u0 + camera.px * std::tan(centre + side * spread);
    double worst = 0.0;
    for (int v = 200; v <= 280; v += 10) {
      // Coverage summed over a window across the limb: the covered length, from the window's
      // inner end (fully on the cylinder) to the limb.
      const int inner = static_cast<int>(std::floor(limb_u)) - side * 4;
      double covered = 0.0;
      for (int k = 0; k <= 8; ++k) {
        const int u = inner + side * k;
        covered += 1.0 - (static_cast<double>(on_light.image(v, u)) - on_dark.image(v, u)) / 100.0;
      }
      const double measured = inner - side * 0.5 + side * covered;
      worst = std::max(worst, std::abs(measured - limb_u));
    }
    INFO("limb " << side << " at u = " << limb_u << ": worst row off by " << worst << " px");
    CHECK(worst < 1e-3);  // analytic split along the limb: float rounding only
  }
}
