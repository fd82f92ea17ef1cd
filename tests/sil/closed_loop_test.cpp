// The closed loop (SIL, one process, lockstep): each shipped scenario runs through the
// real controller application, the CAN protocol on the loopback bus and the simulated arm, and
// must converge within its iteration budget, to its final pose accuracy, with ‖s − s*‖ decreasing
// monotonically (up to the measurement noise) after the first iterations.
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

struct Expectation {
  const char* file;
  int max_iterations;            // budget: the measured count plus a margin (see each case)
  double max_translation_mm;
  double max_rotation_deg;
  bool check_oscillation;        // §2.2.1: "no oscillation in the feature errors"
  bool starts_partly_out_of_view = false;  // §2.2.2
};

std::unique_ptr<sil::ClosedLoop> run(const std::string& file) {
  auto loop = std::make_unique<sil::ClosedLoop>(sil::load_scenario(kScenarios + "/" + file));
  loop->run();
  return loop;
}

// Noise band of ‖s − s*‖: the convergence threshold. The controller reports convergence only
// after ‖s − s*‖ stayed below it for several steps, so the measurement noise of the error norm
// is below it; an increase smaller than that is noise, not divergence.
double noise_band(const sil::ClosedLoop& loop) { return loop.scenario().controller.convergence_threshold; }

// Largest increase of ‖s − s*‖ from one iteration to the next, from iteration `from` on.
double largest_increase(const std::vector<runner::IterationRecord>& r, std::size_t from) {
  double worst = 0.0;
  for (std::size_t k = from + 1; k < r.size(); ++k) worst = std::max(worst, r[k].error_norm - r[k - 1].error_norm);
  return worst;
}

// Sign changes of feature i's error, counting only excursions beyond ±band (an oscillation
// crosses zero and comes back; an exponential decrease crosses it at most once, if at all).
int sign_changes(const std::vector<runner::IterationRecord>& r, int feature, double band) {
  int changes = 0;
  int last_sign = 0;
  for (const runner::IterationRecord& x : r) {
    const double e = x.error(feature);
    const int sign = e > band ? 1 : (e < -band ? -1 : 0);
    if (sign != 0 && last_sign != 0 && sign != last_sign) ++changes;
    if (sign != 0) last_sign = sign;
  }
  return changes;
}

void check_run(const Expectation& x) {
  const std::unique_ptr<sil::ClosedLoop> run_of_file = run(x.file);
  const sil::ClosedLoop& loop = *run_of_file;
  const runner::RunSummary s = loop.summary();
  INFO(x.file << ": " << s.stop_reason << " after " << s.iterations << " iterations, error "
              << s.final_translation_error_mm << " mm " << s.final_rotation_error_deg << " deg, invariants "
              << s.invariants << ", peak " << s.peak_translation_speed_m_s << " m/s " << s.peak_rotation_speed_deg_s
              << " deg/s");
  REQUIRE(s.converged);
  if (x.starts_partly_out_of_view) CHECK(loop.records().front().visible_fraction < 0.95);
  CHECK(s.iterations <= x.max_iterations);
  CHECK(s.final_translation_error_mm < x.max_translation_mm);
  CHECK(s.final_rotation_error_deg < x.max_rotation_deg);
  // The controller's saturation holds: no component above its limit (the scenario's, 0.2 m/s and
  // 0.7 rad/s in the paper's §2 runs; the whole twist is scaled, so the norm may reach √3 times it).
  double peak_v = 0.0, peak_w = 0.0;
  for (const runner::IterationRecord& r : loop.records()) {
    peak_v = std::max(peak_v, r.velocity.head<3>().cwiseAbs().maxCoeff());
    peak_w = std::max(peak_w, r.velocity.tail<3>().cwiseAbs().maxCoeff());
  }
  CHECK(peak_v <= loop.scenario().controller.max_linear_speed * (1.0 + 1e-12));
  CHECK(peak_w <= loop.scenario().controller.max_angular_speed * (1.0 + 1e-12));
  // Monotone decrease after the first iterations (the first ones may rise while the mean
  // interaction matrix and the saturation settle).
  const std::size_t settle = 10;
  const double band = noise_band(loop);
  CHECK(largest_increase(loop.records(), settle) <= band);
  if (x.check_oscillation) {
    for (int i = 0; i < 6; ++i) {
      INFO("feature " << i);
      CHECK(sign_changes(loop.records(), i, 10.0 * band) <= 1);
    }
  }
}

}  // namespace

// Budgets: the iterations measured (with the 50 iterations run on after convergence) plus about
// 30 %. Pose bounds: the 1 mm and 0.1° for §2.2.1; elsewhere the floor that 2 grey levels
// of sensor noise (0.05 px of tracking noise for points) leave, measured, times about 2 — the
// symmetric object's s_x, s_y are the least sensitive to ω_x, ω_y, hence its wider bound.

TEST_CASE("paper_2_2_1_complex_object_converges_from_a_large_displacement", "[sil]") {
  check_run({"paper_2_2_1_complex_object.yaml", 600, 1.0, 0.1, true});  // measured 454, 0.24 mm, 0.028°
}

// [release_only]: the law of the plate below and the object of the case above; the sanitizer build
// leaves it out (tests/CMakeLists.txt).
TEST_CASE("paper_2_2_1_start_converges_with_the_default_plane_pose_law", "[sil][release_only]") {
  check_run({"paper_2_2_1_plane_pose.yaml", 550, 1.0, 0.1, true});  // measured 420, 0.15 mm, 0.016°
}

TEST_CASE("plate_with_holes_from_a_bitmap_converges_with_the_default_plane_pose_law", "[sil]") {
  check_run({"plate_with_holes.yaml", 570, 0.6, 0.07, true});  // measured 438, 0.25 mm, 0.030°
}

TEST_CASE("paper_2_2_2_converges_despite_calibration_depth_lighting_and_field_of_view_errors", "[sil]") {
  check_run({"paper_2_2_2_calibration_errors.yaml", 550, 2.0, 0.2, false, true});  // measured 409, 0.78 mm, 0.088°
}

TEST_CASE("symmetric_rectangle_converges", "[sil]") {
  check_run({"symmetric_rectangle.yaml", 600, 5.0, 0.6, false});  // measured 432, 2.6 mm, 0.30°
}

TEST_CASE("symmetric_rectangle_converges_with_the_plane_pose_law_to_a_quarter_of_the_symmetric_features_error", "[sil]") {
  check_run({"symmetric_rectangle_plane_pose.yaml", 480, 1.3, 0.17, true});  // measured 368, 0.62 mm, 0.081°
}

TEST_CASE("point_set_converges_with_discrete_moments", "[sil]") {
  check_run({"point_set.yaml", 450, 1.5, 0.17, false});  // measured 338, 0.70 mm, 0.084°
}
