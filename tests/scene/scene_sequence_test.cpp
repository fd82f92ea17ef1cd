// The sequences as the tracker will see them: the object framed and at the right depth, slow
// enough for a ±7 px search, faces appearing and disappearing, the occlusion and lighting phases
// where they belong, and the same bytes for the same seed.
#include <catch2/catch.hpp>

#include <cmath>
#include <set>

#include "vservo/sim/scene/sequence_generator.hpp"

using namespace vservo::sim::scene;

namespace {

const SceneObject kObjects[] = {SceneObject::box, SceneObject::nonconvex, SceneObject::box_cylinder};

// The model's points plus points around every cylinder's rims: what bounds its projection.
std::vector<Eigen::Vector3d> outline_points(const ObjectModel& m) {
  std::vector<Eigen::Vector3d> p = m.points;
  for (const auto& c : m.cylinders) {
    const Eigen::Vector3d a = m.points[static_cast<std::size_t>(c.axis_first)],
                          b = m.points[static_cast<std::size_t>(c.axis_second)];
    const Eigen::Vector3d axis = (b - a).normalized();
    const Eigen::Vector3d e1 = axis.cross(Eigen::Vector3d::UnitX()).normalized(), e2 = axis.cross(e1);
    for (int k = 0; k < 64; ++k) {
      const double t = 2.0 * M_PI * k / 64.0;
      for (const Eigen::Vector3d& end : {a, b}) p.push_back(end + c.radius * (std::cos(t) * e1 + std::sin(t) * e2));
    }
  }
  return p;
}

// Whether image point q lies inside polygon `loop` (even–odd).
bool inside(const std::vector<Eigen::Vector2d>& loop, const Eigen::Vector2d& q) {
  bool in = false;
  for (std::size_t i = 0, j = loop.size() - 1; i < loop.size(); j = i++) {
    if ((loop[i].y() > q.y()) != (loop[j].y() > q.y()) &&
        q.x() < loop[i].x() + (q.y() - loop[i].y()) * (loop[j].x() - loop[i].x()) / (loop[j].y() - loop[i].y())) {
      in = !in;
    }
  }
  return in;
}

// Whether some vertex of a face turned towards the camera is hidden by another such face of the
// same object (the ray to it meets that face's plane, inside the face, nearer than the vertex).
bool hides_own_vertex(const ObjectModel& m, const vservo::Pose<double>& cMo, const PinholeCamera& camera) {
  struct Front {
    std::vector<Eigen::Vector3d> c;
    std::vector<Eigen::Vector2d> image;
    Eigen::Vector3d n;
  };
  std::vector<Front> front;
  for (const auto& f : m.faces) {
    Front x;
    for (int i : f.points) x.c.push_back(cMo * m.points[static_cast<std::size_t>(i)]);
    x.n = cMo.linear() * face_normal(m, f);
    if (x.n.dot(x.c[0]) >= 0.0) continue;
    for (const auto& p : x.c) x.image.push_back(camera.project(p));
    front.push_back(x);
  }
  for (const Front& f : front) {
    for (const Eigen::Vector3d& p : f.c) {
      const Eigen::Vector3d ray = p / p.z();
      for (const Front& g : front) {
        const double depth = g.n.dot(g.c[0]) / g.n.dot(ray);
        if (depth < p.z() - 1e-6 && inside(g.image, camera.project(p))) return true;
      }
    }
  }
  return false;
}

SequenceOptions options_for(SceneObject object) {
  SequenceOptions o;
  o.object = object;
  return o;
}

}  // namespace

TEST_CASE("sequence_object_stays_in_image_between_0_3_and_0_7_m") {
  for (SceneObject object : kObjects) {
    const SequenceGenerator g(options_for(object));
    const std::vector<Eigen::Vector3d> outline = outline_points(g.model());
    double min_margin = 1e9, min_depth = 1e9, max_depth = 0.0;
    for (int k = 0; k < g.options().frames; ++k) {
      const vservo::Pose<double> cMo = g.pose(k);
      for (const auto& p : outline) {
        const Eigen::Vector3d c = cMo * p;
        const Eigen::Vector2d q = g.camera().project(c);
        min_depth = std::min(min_depth, c.z());
        max_depth = std::max(max_depth, c.z());
        min_margin = std::min({min_margin, q.x(), q.y(), g.camera().width - 1 - q.x(), g.camera().height - 1 - q.y()});
      }
    }
    INFO(scene_object_name(object) << ": depth " << min_depth << " to " << max_depth << " m, margin " << min_margin
                                   << " px");
    CHECK(min_depth > 0.3);
    CHECK(max_depth < 0.7);
    CHECK(min_margin > 20.0);  // room for the tracker's ±7 px search around every edge
  }
}

TEST_CASE("sequence_model_points_move_at_most_5_px_per_frame") {
  for (SceneObject object : kObjects) {
    const SequenceGenerator g(options_for(object));
    const std::vector<Eigen::Vector3d> outline = outline_points(g.model());
    double worst = 0.0;
    for (int k = 1; k < g.options().frames; ++k) {
      for (const auto& p : outline) {
        worst = std::max(worst, (g.camera().project(g.pose(k) * p) - g.camera().project(g.pose(k - 1) * p)).norm());
      }
    }
    INFO(scene_object_name(object) << ": " << worst << " px");
    CHECK(worst < 5.0);
  }
}

TEST_CASE("sequence_faces_appear_and_disappear") {
  for (SceneObject object : kObjects) {
    const SequenceGenerator g(options_for(object));
    std::set<std::vector<bool>> visible_sets;
    for (int k = 0; k < g.options().frames; ++k) {
      std::vector<bool> visible;
      for (const auto& f : g.model().faces) {
        const Eigen::Vector3d n = g.pose(k).linear() * face_normal(g.model(), f);
        visible.push_back(n.dot(g.pose(k) * g.model().points[static_cast<std::size_t>(f.points[0])]) < 0.0);
      }
      visible_sets.insert(visible);
    }
    INFO(scene_object_name(object));
    CHECK(visible_sets.size() >= 3);
  }
}

TEST_CASE("sequence_nonconvex_object_hides_some_of_its_own_edges") {
  const SequenceGenerator g(options_for(SceneObject::nonconvex));
  int frames_with_hidden_vertex = 0;
  for (int k = 0; k < g.options().frames; ++k)
    frames_with_hidden_vertex += hides_own_vertex(g.model(), g.pose(k), g.camera()) ? 1 : 0;
  INFO(frames_with_hidden_vertex << " of " << g.options().frames << " frames");
  CHECK(frames_with_hidden_vertex >= 15);
  // A convex box never does.
  const SequenceGenerator box(options_for(SceneObject::box));
  for (int k = 0; k < box.options().frames; k += 10)
    CHECK_FALSE(hides_own_vertex(box.model(), box.pose(k), box.camera()));
}

TEST_CASE("sequence_occlusion_phase_covers_30_percent") {
  for (SceneObject object : kObjects) {
    const SequenceGenerator g(options_for(object));
    const SequencePhases& p = g.phases();
    CHECK(p.occlusion_first >= 30);  // not at the first frames: the tracker starts unoccluded
    int held = 0;
    for (int k = p.occlusion_first; k < p.occlusion_last; ++k) {
      if (!p.in_occlusion_hold(k)) continue;
      const double f = g.render(k).occluded_fraction;
      INFO(scene_object_name(object) << " frame " << k << ": " << f);
      CHECK(f == Approx(0.30).margin(0.02));
      ++held;
    }
    CHECK(held >= 15);
    CHECK(g.render(p.occlusion_first - 10).occluded_fraction == 0.0);
    CHECK(g.render(p.occlusion_last + 10).occluded_fraction == 0.0);
  }
}

TEST_CASE("sequence_lighting_changes_only_inside_its_phase") {
  const SequenceGenerator g(options_for(SceneObject::box));
  const SequencePhases& p = g.phases();
  CHECK(p.lighting_first > p.occlusion_last);
  CHECK(g.lighting(p.lighting_first - 1).is_neutral());
  CHECK(g.lighting(p.lighting_last).is_neutral());
  const Lighting middle = g.lighting((p.lighting_first + p.lighting_last) / 2);
  CHECK(middle.gain < 0.7);
  CHECK(middle.gradient > 0.35);
  SequenceOptions dark = options_for(SceneObject::box);
  dark.lighting = false;
  CHECK(SequenceGenerator(dark).lighting((p.lighting_first + p.lighting_last) / 2).is_neutral());
}

TEST_CASE("sequence_same_seed_gives_same_bytes") {
  SequenceOptions o = options_for(SceneObject::box_cylinder);
  const SequenceGenerator a(o), b(o);
  const int k = a.phases().occlusion_first + 10;  // occluder, noise and texture all in play
  const cv::Mat1b fa = a.render(k).image, fb = b.render(k).image;
  CHECK(cv::countNonZero(fa != fb) == 0);
  o.seed = 2;
  const cv::Mat1b fc = SequenceGenerator(o).render(k).image;
  CHECK(cv::countNonZero(fa != fc) > fa.rows * fa.cols / 2);
}

TEST_CASE("sequence_noise_has_the_requested_sigma") {
  SequenceOptions o = options_for(SceneObject::box);
  o.noise_sigma = 2.0;
  const SequenceFrame f = SequenceGenerator(o).render(5);
  cv::Mat1f clean;
  f.render.image.convertTo(clean, CV_32F);
  cv::Mat1f noisy;
  f.image.convertTo(noisy, CV_32F);
  // Where the clean image is well inside [0, 255] (no saturation by the conversion to 8 bits).
  const cv::Mat unsaturated = (clean > 15.0f) & (clean < 240.0f);
  cv::Scalar mean, sigma;
  cv::meanStdDev(noisy - clean, mean, sigma, unsaturated);
  // Rounding to integers adds a uniform error of variance 1/12 grey level².
  CHECK(sigma[0] == Approx(std::sqrt(4.0 + 1.0 / 12.0)).epsilon(0.02));
  CHECK(std::abs(mean[0]) < 0.05);
}
