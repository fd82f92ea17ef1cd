// The controller's per-image math never touches the heap: features, current-pose L, pseudo-inverse
// and control law run with Eigen's runtime malloc check armed and with every operator new counted.
// (The link-time ban on the target image is the proof for the firmware; this is the host check.)
#undef NDEBUG  // Eigen's malloc check is an eigen_assert: keep it active in every build type
// EIGEN_NO_MALLOC (set for everything linked to vservo::common) makes any Eigen heap use an
// eigen_assert failure; here that assertion is counted instead of aborting.
static int g_eigen_heap_uses = 0;
#define eigen_assert(x) \
  do {                  \
    if (!(x)) ++g_eigen_heap_uses; \
  } while (false)

#include <catch2/catch.hpp>

#include "planar_scene.hpp"
#include "vservo/core/control_law.hpp"
#include "vservo/core/feature_error.hpp"
#include "vservo/core/interaction_model.hpp"
#include "vservo/core/invariant_selection.hpp"
#include "vservo/core/moment_servo.hpp"

#include "allocation_counter.hpp"

using namespace vservo;

TEMPLATE_TEST_CASE("control_step_math_does_not_allocate", "[no_heap]", double, float) {
  using S = TestType;
  // Prepare outside the checked region (test geometry uses std::vector).
  auto to = [](const MomentSet<double>& m) {
    MomentSet<S> out;
    out.kind = m.kind;
    for (std::size_t k = 0; k < m.m.size(); ++k) out.m[k] = static_cast<S>(m.m[k]);
    return out;
  };
  const MomentSet<S> desired = to(test::image_polygon_moments(test::camera_pose(0.5), test::complex_shape()));
  const MomentSet<S> current =
      to(test::image_polygon_moments(test::camera_pose(0.6, Eigen::Vector3d(0.2, -0.1, 0.4), 0.03, 0.0), test::complex_shape()));
  const Plane<S> plane = Plane<S>::fronto_parallel(S(0.5));

  const int new_before = test::g_allocations;
  test::g_count_allocations = true;
  const auto choice = select_invariants(desired, plane, S(0.5), ObjectSymmetry::non_symmetric);
  const auto ref = make_feature_reference(desired, S(0.5), choice.config);
  const auto at_desired = compute_features_and_interaction(desired, plane, choice.config, ref.reference);
  const auto sample = compute_features_and_interaction(current, plane, choice.config, ref.reference);
  const auto command = compute_velocity(feature_error(sample.s, at_desired.s, choice.config.alpha),
                                        select_interaction(InteractionModel::mean, at_desired.interaction, sample.interaction),
                                        ControlLawConfig<S>{});
  test::g_count_allocations = false;
  const int new_calls = test::g_allocations - new_before;

  REQUIRE(command.status == ControlStatus::ok);
  CHECK(new_calls == 0);
  CHECK(g_eigen_heap_uses == 0);
}

TEMPLATE_TEST_CASE("plane_pose_law_step_does_not_allocate", "[no_heap]", double, float) {
  // The plane-pose law's reference, its first (global) estimate and a warm-started one: the
  // Levenberg–Marquardt normal equations are the products most likely to reach Eigen's heap path.
  using S = TestType;
  auto to = [](const MomentSet<double>& m) {
    MomentSet<S> out;
    out.kind = m.kind;
    for (std::size_t k = 0; k < m.m.size(); ++k) out.m[k] = static_cast<S>(m.m[k]);
    return out;
  };
  const MomentSet<S> desired = to(test::image_polygon_moments(test::camera_pose(0.5), test::complex_shape()));
  const MomentSet<S> current =
      to(test::image_polygon_moments(test::camera_pose(0.6, Eigen::Vector3d(0.2, -0.1, 0.4), 0.03, 0.0), test::complex_shape()));
  MomentServoSettings settings;
  settings.law = MomentLaw::plane_pose;
  MomentServo<S> servo;

  const int new_before = test::g_allocations;
  const int eigen_before = g_eigen_heap_uses;
  test::g_count_allocations = true;
  const FeatureStatus reference = servo.set_desired(desired, S(0.5), settings);
  const MomentServoStep<S> global = servo.step(current, ControlLawConfig<S>{});
  const MomentServoStep<S> warm = servo.step(current, ControlLawConfig<S>{});
  test::g_count_allocations = false;

  REQUIRE(reference == FeatureStatus::ok);
  REQUIRE(global.ok());
  REQUIRE(warm.ok());
  CHECK(test::g_allocations == new_before);
  CHECK(g_eigen_heap_uses == eigen_before);
}

TEST_CASE("heap_checks_detect_an_allocation", "[no_heap]") {
  // The two detectors work: a dynamic Eigen matrix and a new-expression are both seen.
  const int eigen_before = g_eigen_heap_uses;
  Eigen::MatrixXd dynamic(40, 40);
  CHECK(g_eigen_heap_uses > eigen_before);
  const int new_before = test::g_allocations;
  test::g_count_allocations = true;
  delete new int(3);
  test::g_count_allocations = false;
  CHECK(test::g_allocations == new_before + 1);
  dynamic.setZero();
}
