// Paper §3 in the closed loop (SIL, one process, lockstep): the textured box rendered over clutter
// from the arm's camera, its pose measured in every image by the model-based edge tracker, sent as
// ObjectPose over the loopback CAN bus to the real controller application, whose 2½D servo moves
// the simulated arm. Each shipped pose scenario must do what the paper reports: the positioning
// from a large displacement within 35 images at its speeds, through occlusions and a lighting
// change, the rigid link to a moving object, and a safe stop when the object is hidden.
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include <catch2/catch.hpp>

#include "vservo/sil/closed_loop.hpp"
#include "vservo/sil/scenario_file.hpp"

using namespace vservo;

namespace {

const std::string kScenarios = VSERVO_SCENARIO_DIR;
constexpr double kDegree = M_PI / 180.0;

std::unique_ptr<sil::ClosedLoop> run(const std::string& file) {
  auto loop = std::make_unique<sil::ClosedLoop>(sil::load_scenario(kScenarios + "/" + file));
  loop->run();
  return loop;
}

// The first image from which the camera stays within (mm, deg) of the desired pose to the end of
// the records, or −1.
int positioned_from(const std::vector<runner::IterationRecord>& records, double mm, double deg) {
  int from = -1;
  for (const runner::IterationRecord& r : records) {
    const bool inside = r.translation_error_m * 1e3 <= mm && r.rotation_error_rad <= deg * kDegree;
    if (!inside) from = -1;
    if (inside && from < 0) from = r.iteration;
  }
  return from;
}

bool tracker_never_lost(const std::vector<runner::IterationRecord>& records) {
  return std::all_of(records.begin(), records.end(), [](const runner::IterationRecord& r) { return r.measured; });
}

// Mean of the camera's distance to the desired pose (relative to the object) over the records
// from iteration `from` on: the steady tracking error of a moving object.
double mean_translation_error_mm(const std::vector<runner::IterationRecord>& records, int from) {
  double sum = 0.0;
  int n = 0;
  for (const runner::IterationRecord& r : records) {
    if (r.iteration < from) continue;
    sum += r.translation_error_m * 1e3;
    ++n;
  }
  return n > 0 ? sum / n : INFINITY;
}

// A positioning's checks: converged, never lost, within (mm, deg) for good by the 35th image, and
// within 1 mm and 0.2° after settling.
void check_positioned_within_35_images(const sil::ClosedLoop& loop, double mm, double deg) {
  const runner::RunSummary s = loop.summary();
  const int positioned = positioned_from(loop.records(), mm, deg);
  INFO(s.stop_reason << ", positioned from image " << positioned << ", final " << s.final_translation_error_mm
                     << " mm " << s.final_rotation_error_deg << "°");
  CHECK(s.converged);
  CHECK(tracker_never_lost(loop.records()));
  CHECK(positioned >= 0);
  CHECK(positioned + 1 <= 35);  // images 0 … positioned
  CHECK(s.final_translation_error_mm <= 1.0);
  CHECK(s.final_rotation_error_deg <= 0.2);
}

}  // namespace

// The paper: "less than 35 frames were acquired during the entire positioning task up until
// convergence", at up to 23 cm/s and 85°/s. Positioned here means within 2 mm and 0.5° of the
// desired pose for good (the tracker's own noise is ~0.1 mm); after settling, within 1 mm and 0.2°.
TEST_CASE("the_pose_servo_positions_the_camera_within_35_images_from_16_cm_and_45_degrees") {
  const auto loop = run("paper_3_pose_positioning.yaml");
  const auto& records = loop->records();
  const runner::RunSummary s = loop->summary();
  INFO("stop: " << s.stop_reason << ", initial " << s.initial_translation_error_mm << " mm "
                << s.initial_rotation_error_deg << "°, peak " << s.peak_translation_speed_m_s << " m/s "
                << s.peak_rotation_speed_deg_s << "°/s");
  REQUIRE(s.initial_translation_error_mm >= 150.0);
  REQUIRE(s.initial_rotation_error_deg >= 40.0);
  CHECK(s.converged);
  CHECK(tracker_never_lost(records));
  const int positioned = positioned_from(records, 2.0, 0.5);
  INFO("positioned (2 mm, 0.5°) from image " << positioned);
  CHECK(positioned >= 0);
  CHECK(positioned + 1 <= 35);  // images 0 … positioned
  CHECK(s.peak_translation_speed_m_s >= 0.20);
  CHECK(s.peak_rotation_speed_deg_s >= 80.0);
  CHECK(s.final_translation_error_mm <= 1.0);
  CHECK(s.final_rotation_error_deg <= 0.2);
}

// The same start and settings on the other models of the renderer: the non-convex block (an edge
// of its step hides another) and the box with a cylinder (limbs and a circle among the features).
// Positioned within 5 mm and 1° in 35 images; after settling, within 1 mm and 0.2°.
TEST_CASE("the_pose_servo_positions_on_the_non_convex_block_and_the_box_with_a_cylinder") {
  for (const sim::scene::SceneObject object : {sim::scene::SceneObject::nonconvex, sim::scene::SceneObject::box_cylinder}) {
    sil::Scenario scenario = sil::load_scenario(kScenarios + "/paper_3_pose_positioning.yaml");
    scenario.model.object = object;
    sil::ClosedLoop loop(scenario);
    loop.run();
    INFO("object " << sim::scene::scene_object_name(object));
    check_positioned_within_35_images(loop, 5.0, 1.0);
  }
}

// The paper's manual initialisation is never exact: the tracker started 5–8 mm and 2–3° off the
// first image's true pose finds the object within the first images, and the positioning is as
// fast and as accurate.
TEST_CASE("the_pose_servo_positions_from_an_inexact_manual_initialisation") {
  sil::Scenario scenario = sil::load_scenario(kScenarios + "/paper_3_pose_positioning.yaml");
  scenario.model.initialisation_error = {0.005, -0.004, 0.008, 2.0, -1.5, 3.0};
  sil::ClosedLoop loop(scenario);
  loop.run();
  check_positioned_within_35_images(loop, 2.0, 0.5);
}

// Paper Fig. 4: partial occlusions by a hand and lighting variations, the tracker never lost.
TEST_CASE("the_pose_servo_converges_through_passing_occlusions_and_a_lighting_change") {
  const auto loop = run("paper_3_pose_occlusion_lighting.yaml");
  const auto& records = loop->records();
  const runner::RunSummary s = loop->summary();
  INFO("stop: " << s.stop_reason << ", least visible " << s.min_visible_fraction);
  CHECK(s.converged);
  CHECK(tracker_never_lost(records));
  CHECK(s.min_visible_fraction <= 0.5);  // the boards did hide much of the object
  CHECK(s.final_translation_error_mm <= 1.0);
  CHECK(s.final_rotation_error_deg <= 0.2);
}

// The scenario run with the plain law v = −λ L⁺ e (the paper's: no prediction, the default) or with
// the motion compensation v = −L⁺ (λ e + ê_t) (what the moving-object scenarios set).
std::unique_ptr<sil::ClosedLoop> run_with_feed_forward(const std::string& file, bool feed_forward) {
  sil::Scenario scenario = sil::load_scenario(kScenarios + "/" + file);
  scenario.controller.feed_forward = feed_forward;
  auto loop = std::make_unique<sil::ClosedLoop>(scenario);
  loop->run();
  return loop;
}

// The rigid link to an object on a conveyor at 5 cm/s (from image 60; steady from 150). The plain
// law lags by (∂e/∂t)/λ: 50 mm/s over λ(0) = 15/s plus a period's delay, ≈ 4 mm (measured 4.4);
// the motion compensation removes the lag but for the estimate's noise (measured 0.07 mm): at
// least 5× less, with the positioning before it as fast and no fault.
TEST_CASE("the_motion_compensation_cuts_the_steady_lag_behind_a_conveyor_at_least_five_times") {
  const auto plain = run_with_feed_forward("paper_3_pose_conveyor.yaml", false);
  const auto compensated = run_with_feed_forward("paper_3_pose_conveyor.yaml", true);
  for (const auto* loop : {plain.get(), compensated.get()}) {
    INFO("stop: " << loop->summary().stop_reason);
    CHECK(loop->summary().stop_reason == "iteration limit");
    CHECK(tracker_never_lost(loop->records()));
    const int positioned = positioned_from(
        std::vector<runner::IterationRecord>(loop->records().begin(), loop->records().begin() + 60), 2.0, 0.5);
    CHECK(positioned >= 0);
    CHECK(positioned + 1 <= 35);
  }
  const double plain_lag = mean_translation_error_mm(plain->records(), 150);
  const double compensated_lag = mean_translation_error_mm(compensated->records(), 150);
  INFO("steady error: plain " << plain_lag << " mm, compensated " << compensated_lag << " mm");
  CHECK(plain_lag >= 2.0);  // the lag is there to remove
  CHECK(plain_lag <= 10.0);
  CHECK(compensated_lag * 5.0 <= plain_lag);
}

// Carried by hand (up to 3 cm and 10° per axis): the camera stays rigidly linked, the plain law
// within about 1 cm and 2° (measured worst 10 mm, 2.0°), the compensated one within a quarter of
// that (measured 2.4 mm, 0.5°): the motion's changing velocity is estimated with a lag.
// [release_only]: the law, the tracker and the feed-forward of the conveyor case above, with another
// motion; the sanitizer build leaves it out (tests/CMakeLists.txt).
TEST_CASE("the_pose_servo_keeps_the_rigid_link_to_an_object_carried_by_hand", "[release_only]") {
  for (const bool feed_forward : {false, true}) {
    const auto loop = run_with_feed_forward("paper_3_pose_hand_motion.yaml", feed_forward);
    const auto& records = loop->records();
    INFO("feed-forward " << feed_forward << ", stop: " << loop->summary().stop_reason);
    CHECK(loop->summary().stop_reason == "iteration limit");
    CHECK(tracker_never_lost(records));
    double worst_mm = 0.0;
    double worst_deg = 0.0;
    for (const runner::IterationRecord& r : records) {
      if (r.iteration < 100) continue;
      worst_mm = std::max(worst_mm, r.translation_error_m * 1e3);
      worst_deg = std::max(worst_deg, r.rotation_error_rad / kDegree);
    }
    INFO("worst error while carried: " << worst_mm << " mm, " << worst_deg << "°");
    CHECK(worst_mm <= (feed_forward ? 5.0 : 20.0));
    CHECK(worst_deg <= (feed_forward ? 1.0 : 4.0));
  }
}

// The object hidden entirely: the tracker reports the image lost, TrackingStatus says so, the
// controller raises tracking_lost and commands zero velocity in that very step, and the run stops.
TEST_CASE("a_hidden_object_stops_the_arm_with_the_tracking_lost_fault") {
  const auto loop = run("paper_3_pose_tracking_lost.yaml");
  const auto& records = loop->records();
  const runner::RunSummary s = loop->summary();
  REQUIRE_FALSE(records.empty());
  const runner::IterationRecord& last = records.back();
  CHECK(s.stop_reason == "fault: tracking lost");
  CHECK(last.fault == protocol::FaultCode::tracking_lost);
  CHECK_FALSE(last.measured);
  CHECK(last.velocity.isZero());
  // Nothing moved the arm on a wrong pose before: the camera was still on its way to the goal.
  CHECK(std::all_of(records.begin(), records.end() - 1, [](const runner::IterationRecord& r) { return r.measured; }));
  CHECK(last.translation_error_m < records.front().translation_error_m);
}
