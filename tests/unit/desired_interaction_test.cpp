// L* of the decoupled features at a fronto-parallel desired pose (paper eq. 2): block-triangular
// with translation block −I, invariants and α blind to translations, α's ω_z entry −1; and the
// per-object selection of the invariants by the condition number of L*.
#include <catch2/catch.hpp>

#include <algorithm>
#include <random>
#include <sstream>

#include "planar_scene.hpp"
#include "vservo/core/invariant_selection.hpp"

using namespace vservo;

namespace {

void check_block_triangular(const InteractionMatrix<double>& l) {
  // Exactly zero in theory; the moments are exact to rounding, so 1e-12 relative to the entries.
  CHECK((l.block<3, 3>(0, 0) + Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-12);
  CHECK(l.block<3, 3>(3, 0).cwiseAbs().maxCoeff() < 1e-12);
  CHECK(l(kAlpha, 5) == Approx(-1.0).epsilon(1e-12));
}

}  // namespace

TEST_CASE("desired_interaction_is_block_triangular_for_a_non_symmetric_object", "[interaction]") {
  const Pose<double> desired = test::camera_pose(0.5);
  const auto m = test::image_polygon_moments(desired, test::complex_shape());
  const auto plane = Plane<double>::fronto_parallel(0.5);
  const auto choice = select_invariants(m, plane, 0.5, ObjectSymmetry::non_symmetric);
  REQUIRE(choice.status == FeatureStatus::ok);
  const auto ref = make_feature_reference(m, 0.5, choice.config);
  const auto sample = compute_features_and_interaction(m, plane, choice.config, ref.reference);
  REQUIRE(sample.status == FeatureStatus::ok);
  INFO("L* =\n" << sample.interaction << "\ninvariants " << invariant_name(choice.config.first) << ","
                << invariant_name(choice.config.second) << " cond " << choice.condition_number);
  check_block_triangular(sample.interaction);
  // The value docs/math.md reports for this object (vs-moments prints it for the sample image).
  CHECK(choice.condition_number == Approx(14.81).epsilon(0.01));
}

TEST_CASE("desired_interaction_is_block_triangular_for_points_and_symmetric_objects", "[interaction]") {
  std::mt19937 rng(13);
  const Pose<double> desired = test::camera_pose(0.5);
  const auto plane = Plane<double>::fronto_parallel(0.5);
  struct Case {
    MomentSet<double> m;
    ObjectSymmetry symmetry;
  };
  const Case cases[] = {{test::image_point_moments(desired, test::random_points(rng, 25, 0.1)), ObjectSymmetry::non_symmetric},
                        {test::image_polygon_moments(desired, test::rectangle(0.08, 0.04)), ObjectSymmetry::centro_symmetric}};
  for (const auto& c : cases) {
    const auto choice = select_invariants(c.m, plane, 0.5, c.symmetry);
    REQUIRE(choice.status == FeatureStatus::ok);
    const auto ref = make_feature_reference(c.m, 0.5, choice.config);
    const auto sample = compute_features_and_interaction(c.m, plane, choice.config, ref.reference);
    REQUIRE(sample.status == FeatureStatus::ok);
    INFO("L* =\n" << sample.interaction << "\ncond " << choice.condition_number);
    check_block_triangular(sample.interaction);
    CHECK(choice.condition_number < 15.0);
  }
}

TEST_CASE("selected_invariants_are_no_worse_conditioned_than_the_fixed_default", "[interaction]") {
  std::mt19937 rng(31);
  const auto plane = Plane<double>::fronto_parallel(0.5);
  for (int trial = 0; trial < 5; ++trial) {
    const auto m = test::image_polygon_moments(test::camera_pose(0.5), test::random_polygon(rng, 9, 0.1));
    const auto choice = select_invariants(m, plane, 0.5, ObjectSymmetry::non_symmetric);
    REQUIRE(choice.status == FeatureStatus::ok);
    const FeatureConfig fixed = FeatureConfig::for_object(ObjectSymmetry::non_symmetric);
    const auto ref = make_feature_reference(m, 0.5, fixed);
    const auto sample = compute_features_and_interaction(m, plane, fixed, ref.reference);
    REQUIRE(sample.status == FeatureStatus::ok);
    CHECK(choice.condition_number <= pseudo_inverse(sample.interaction).condition_number);
  }
}

TEST_CASE("fixed_default_pairs_have_the_best_median_conditioning_over_the_test_objects", "[interaction]") {
  // The table behind FeatureConfig::for_object (docs/math.md): for every pair of rotation
  // invariants, cond(L*) over ten dense and ten discrete test objects at a fronto-parallel pose.
  // The dense default has the best median among pairs whose worst case stays below 300; the
  // discrete default has the best median outright.
  std::mt19937 rng(99);
  std::vector<MomentSet<double>> dense, discrete;
  const Pose<double> desired = test::camera_pose(0.5);
  dense.push_back(test::image_polygon_moments(desired, test::complex_shape()));
  dense.push_back(test::image_polygon_moments(desired, test::triangle()));
  for (int k = 0; k < 8; ++k) dense.push_back(test::image_polygon_moments(desired, test::random_polygon(rng, 8 + k, 0.1)));
  for (int k = 0; k < 10; ++k) discrete.push_back(test::image_point_moments(desired, test::random_points(rng, 10 + 5 * k, 0.1)));
  const auto plane = Plane<double>::fronto_parallel(0.5);

  for (const auto* objects : {&dense, &discrete}) {
    const MomentKind kind = objects->front().kind;
    double best_median = 1e300;
    FeatureConfig best{};
    std::ostringstream table;
    for (Invariant p : kRotationInvariants) {
      for (Invariant q : kRotationInvariants) {
        if (!(static_cast<int>(p) < static_cast<int>(q))) continue;
        const FeatureConfig config{p, q, AlphaMode::oriented};
        std::vector<double> conds;
        for (const auto& m : *objects) {
          const auto ref = make_feature_reference(m, 0.5, config);
          const auto sample = compute_features_and_interaction(m, plane, config, ref.reference);
          conds.push_back(sample.status == FeatureStatus::ok ? pseudo_inverse(sample.interaction).condition_number : 1e300);
        }
        std::sort(conds.begin(), conds.end());
        const double median = conds[conds.size() / 2], worst = conds.back();
        table << invariant_name(p) << "," << invariant_name(q) << " median " << median << " worst " << worst << "\n";
        if ((kind == MomentKind::discrete || worst < 300.0) && median < best_median) {
          best_median = median;
          best = config;
        }
      }
    }
    const FeatureConfig fallback = FeatureConfig::for_object(ObjectSymmetry::non_symmetric, kind);
    INFO((kind == MomentKind::dense ? "dense" : "discrete") << "\n" << table.str());
    CHECK(best.first == fallback.first);
    CHECK(best.second == fallback.second);
  }
}
