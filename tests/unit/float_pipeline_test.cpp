// The core in float against the core in double on the same inputs: features, interaction matrix
// and commanded velocity, dense and discrete. The float results may differ only by rounding,
// amplified where the math amplifies it: the centred moments come from raw moments (cancellation
// grows with the object's offset from the image centre) and the velocity from L⁻¹ (its condition
// number). Tolerances are ε_float × those factors, measured bounds noted next to each.
#include <catch2/catch.hpp>

#include <random>

#include "planar_scene.hpp"
#include "vservo/core/control_law.hpp"
#include "vservo/core/feature_error.hpp"
#include "vservo/core/interaction_model.hpp"
#include "vservo/core/invariant_selection.hpp"

using namespace vservo;

namespace {

MomentSet<float> to_float(const MomentSet<double>& m) {
  MomentSet<float> out;
  out.kind = m.kind;
  for (std::size_t k = 0; k < m.m.size(); ++k) out.m[k] = static_cast<float>(m.m[k]);
  return out;
}

Plane<float> to_float(const Plane<double>& p) {
  return {static_cast<float>(p.a), static_cast<float>(p.b), static_cast<float>(p.c)};
}

struct Scene {
  MomentSet<double> desired, current;
  Plane<double> plane;
  ObjectSymmetry symmetry;
};

void compare(const Scene& scene) {
  const auto plane_star = Plane<double>::fronto_parallel(0.5);
  const auto choice = select_invariants(scene.desired, plane_star, 0.5, scene.symmetry);
  REQUIRE(choice.status == FeatureStatus::ok);
  const auto ref_d = make_feature_reference(scene.desired, 0.5, choice.config).reference;
  const auto ref_f = make_feature_reference(to_float(scene.desired), 0.5f, choice.config).reference;
  const auto star_d = compute_features_and_interaction(scene.desired, plane_star, choice.config, ref_d);
  const auto star_f = compute_features_and_interaction(to_float(scene.desired), to_float(plane_star), choice.config, ref_f);
  const auto cur_d = compute_features_and_interaction(scene.current, scene.plane, choice.config, ref_d);
  const auto cur_f = compute_features_and_interaction(to_float(scene.current), to_float(scene.plane), choice.config, ref_f);
  REQUIRE(cur_f.status == FeatureStatus::ok);
  REQUIRE(star_f.status == FeatureStatus::ok);

  const double eps = double(Eigen::NumTraits<float>::epsilon());
  // Features: 1e3 ε ≈ 1.2e-4 relative to each feature's size (measured ≤ 3e-5 here).
  // Rows of L: the same for features built on moments of order <= 4 of a non-symmetric object.
  // Two cases lose more, by cancellation in the raw → centred expansion (its terms are larger
  // than the result by about (|xg|/size)^n and, for a symmetric object, by size³ m00 / |μ3|):
  // the rows of fifth-order invariants and the s_x, s_y rows of a symmetric object seen off-axis
  // agree to 5e-2 of their size in float (measured up to 2e-2). The velocity still agrees to
  // 1e3 ε · cond (below), which is what the control law needs.
  const bool exposed = scene.symmetry == ObjectSymmetry::centro_symmetric;
  for (int k = 0; k < kFeatureCount; ++k) {
    const double scale = std::max({std::abs(cur_d.s(k)), cur_d.interaction.row(k).cwiseAbs().maxCoeff(), 1e-3});
    const Invariant invariant = k == kR1 ? choice.config.first : choice.config.second;
    const bool amplified = (k == kR1 || k == kR2) && (exposed || invariant_order(invariant) == 5);
    INFO("feature " << k);
    CHECK(std::abs(double(cur_f.s(k)) - cur_d.s(k)) < 1e3 * eps * scale);
    CHECK((cur_f.interaction.row(k).cast<double>() - cur_d.interaction.row(k)).cwiseAbs().maxCoeff() <
          (amplified ? 5e-2 : 1e3 * eps) * scale);
  }
  // Velocity: a relative 1e3 ε · cond(L̂) of its size.
  ControlLawConfig<double> law_d;
  law_d.limits = {1e3, 1e3};
  ControlLawConfig<float> law_f;
  law_f.limits = {1e3f, 1e3f};
  const auto v_d = compute_velocity(feature_error(cur_d.s, star_d.s, choice.config.alpha),
                                    select_interaction(InteractionModel::mean, star_d.interaction, cur_d.interaction), law_d);
  const auto v_f = compute_velocity(feature_error(cur_f.s, star_f.s, choice.config.alpha),
                                    select_interaction(InteractionModel::mean, star_f.interaction, cur_f.interaction), law_f);
  REQUIRE(v_d.status == ControlStatus::ok);
  REQUIRE(v_f.status == ControlStatus::ok);
  INFO("double " << v_d.velocity.transpose() << "\nfloat  " << v_f.velocity.transpose() << "\ncond " << v_d.condition_number);
  CHECK((v_f.velocity.cast<double>() - v_d.velocity).norm() < 1e3 * eps * v_d.condition_number * v_d.velocity.norm());
}

}  // namespace

TEST_CASE("float_core_matches_double_core_for_dense_regions", "[float]") {
  const auto shape = test::complex_shape();
  for (const auto& cMo : {test::camera_pose(0.6, Eigen::Vector3d(0.3, -0.2, 0.7), 0.05, -0.03),
                          test::camera_pose(0.8, Eigen::Vector3d(-0.5, 0.3, 2.0), -0.08, 0.06)}) {
    compare({test::image_polygon_moments(test::camera_pose(0.5), shape), test::image_polygon_moments(cMo, shape),
             test::object_plane(cMo), ObjectSymmetry::non_symmetric});
    compare({test::image_polygon_moments(test::camera_pose(0.5), test::rectangle(0.08, 0.04)),
             test::image_polygon_moments(cMo, test::rectangle(0.08, 0.04)), test::object_plane(cMo),
             ObjectSymmetry::centro_symmetric});
  }
}

TEST_CASE("float_core_matches_double_core_for_point_sets", "[float]") {
  std::mt19937 rng(67);
  const auto points = test::random_points(rng, 30, 0.1);
  const auto cMo = test::camera_pose(0.6, Eigen::Vector3d(0.3, -0.2, 0.7), 0.05, -0.03);
  compare({test::image_point_moments(test::camera_pose(0.5), points), test::image_point_moments(cMo, points),
           test::object_plane(cMo), ObjectSymmetry::non_symmetric});
}
