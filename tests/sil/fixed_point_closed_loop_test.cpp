// Every shipped scenario (scenarios/*.yaml) through the SIL closed loop twice, with the controller
// computing in double and in the fixed-point format of cores without an FPU (app::FixedScalar):
// the fixed-point controller ends as the double one does (converged, or not: a hand-held object
// keeps moving, a lost tracker faults), its final pose error within twice the double
// controller's — the arm's true pose against the desired one, translation and rotation each
// (docs/math.md, "The controller in fixed point"). The plane-pose law, which the fixed-point
// controller does not implement, is refused before the run. One test per scenario, so that ctest
// runs them in parallel.
#include <algorithm>
#include <filesystem>
#include <iterator>
#include <string>

#include <catch2/catch.hpp>

#include "vservo/sil/closed_loop.hpp"
#include "vservo/sil/scenario_file.hpp"

using namespace vservo;

namespace {

const std::string kScenarios = VSERVO_SCENARIO_DIR;

// The pose error below which a ratio means nothing: the tracker's and the wire's resolution
// (2⁻²⁰ m, 2⁻²¹ rad on the wire; the arm's joint telemetry 2⁻²⁰ rad).
constexpr double kFloorMm = 0.005;
constexpr double kFloorDeg = 0.0005;

runner::RunSummary run(const std::string& file, sil::ControllerScalar scalar) {
  sil::Scenario scenario = sil::load_scenario(kScenarios + "/" + file);
  scenario.controller_scalar = scalar;
  sil::ClosedLoop loop(scenario);
  loop.run();
  return loop.summary();
}

void check_within_twice_double(const std::string& file) {
  const runner::RunSummary d = run(file, sil::ControllerScalar::double_precision);
  const runner::RunSummary f = run(file, sil::ControllerScalar::fixed_point);
  INFO(file << ": double " << d.stop_reason << " after " << d.iterations << ", " << d.final_translation_error_mm
            << " mm " << d.final_rotation_error_deg << " deg; fixed " << f.stop_reason << " after " << f.iterations
            << ", " << f.final_translation_error_mm << " mm " << f.final_rotation_error_deg << " deg; ratio "
            << f.final_translation_error_mm / d.final_translation_error_mm << ", "
            << f.final_rotation_error_deg / d.final_rotation_error_deg);
  CHECK(f.converged == d.converged);
  CHECK(f.final_translation_error_mm <= 2.0 * std::max(d.final_translation_error_mm, kFloorMm));
  CHECK(f.final_rotation_error_deg <= 2.0 * std::max(d.final_rotation_error_deg, kFloorDeg));
}

void check_plane_pose_refused(const std::string& file) {
  sil::Scenario scenario = sil::load_scenario(kScenarios + "/" + file);
  scenario.controller_scalar = sil::ControllerScalar::fixed_point;
  CHECK_THROWS_WITH(sil::ClosedLoop(scenario), Catch::Contains("does not implement the plane-pose moment law"));
}

}  // namespace

#define VSERVO_SCENARIO_CASE(file) \
  TEST_CASE("fixed_point_controller_within_twice_double_" file) { check_within_twice_double(file ".yaml"); }
// [release_only]: a case whose every code path another case here runs in the fixed-point controller,
// and the double controller's in its own closed-loop test; the sanitizer build leaves it out
// (tests/CMakeLists.txt).
#define VSERVO_SCENARIO_CASE_RELEASE_ONLY(file) \
  TEST_CASE("fixed_point_controller_within_twice_double_" file, "[release_only]") { \
    check_within_twice_double(file ".yaml");                                          \
  }
#define VSERVO_PLANE_POSE_CASE(file) \
  TEST_CASE("fixed_point_controller_refuses_the_plane_pose_law_" file) { check_plane_pose_refused(file ".yaml"); }

VSERVO_SCENARIO_CASE("paper_2_2_1_complex_object")
VSERVO_PLANE_POSE_CASE("paper_2_2_1_plane_pose")
VSERVO_SCENARIO_CASE_RELEASE_ONLY("paper_2_2_2_calibration_errors")  // the law of paper_2_2_1_complex_object
VSERVO_SCENARIO_CASE("paper_2_3_points_klt")
VSERVO_SCENARIO_CASE_RELEASE_ONLY("paper_2_3_points_occlusion")  // the law of paper_2_3_points_klt
// Known to fail, and pinned so (should-fail: this case fails the run the day it passes, and the
// tag comes off). The SSD point set's final error at one seed is not a measure of the arithmetic:
// its integer block matcher snaps each of 30 points to whole pixels, and a difference in the
// last bits of a velocity sends the tracked points, and where the arm settles, elsewhere. Over
// the run seeds 1 … 36, double ends 0.47–10.4 mm from the goal, and float, whose rounding is the
// only difference, ends 5.8×, 6.6× and 5.7× double's at seeds 6, 8 and 35. The shipped seed (5) is
// double's sixth-luckiest (1.16 mm) and the fixed-point controller's unluckiest (14.3 mm).
// ssd_seed_distribution_test compares the distributions instead.
TEST_CASE("fixed_point_controller_within_twice_double_paper_2_3_points_ssd", "[!shouldfail][release_only]") {
  check_within_twice_double("paper_2_3_points_ssd.yaml");
}
VSERVO_SCENARIO_CASE("paper_3_pose_conveyor")
VSERVO_SCENARIO_CASE_RELEASE_ONLY("paper_3_pose_hand_motion")  // the feed-forward of paper_3_pose_conveyor
VSERVO_SCENARIO_CASE_RELEASE_ONLY("paper_3_pose_occlusion_lighting")  // the law of paper_3_pose_conveyor
VSERVO_SCENARIO_CASE_RELEASE_ONLY("paper_3_pose_positioning")         // the law of paper_3_pose_conveyor
VSERVO_SCENARIO_CASE("paper_3_pose_tracking_lost")
VSERVO_PLANE_POSE_CASE("plate_with_holes")
VSERVO_SCENARIO_CASE_RELEASE_ONLY("point_set")  // the discrete moments' law of paper_2_3_points_klt
VSERVO_SCENARIO_CASE("symmetric_rectangle")
VSERVO_PLANE_POSE_CASE("symmetric_rectangle_plane_pose")

// Every shipped scenario has its case above.
TEST_CASE("fixed_point_closed_loop_covers_every_shipped_scenario") {
  // NOLINTNEXTLINE: the list is the macro lines above
  const char* covered[] = {"paper_2_2_1_complex_object", "paper_2_2_1_plane_pose", "paper_2_2_2_calibration_errors",
                           "paper_2_3_points_klt", "paper_2_3_points_occlusion", "paper_2_3_points_ssd",
                           "paper_3_pose_conveyor", "paper_3_pose_hand_motion", "paper_3_pose_occlusion_lighting",
                           "paper_3_pose_positioning", "paper_3_pose_tracking_lost", "plate_with_holes", "point_set",
                           "symmetric_rectangle", "symmetric_rectangle_plane_pose"};
  int shipped = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kScenarios)) {
    if (entry.path().extension() != ".yaml") continue;
    ++shipped;
    const std::string stem = entry.path().stem().string();
    INFO(stem);
    CHECK(std::any_of(std::begin(covered), std::end(covered), [&](const char* c) { return stem == c; }));
  }
  CHECK(shipped == static_cast<int>(std::size(covered)));
}
