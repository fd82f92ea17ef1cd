// Paper §2.3 in the closed loop: discrete moments of points tracked in the rendered images
// (measurement tracked_points, host/points), from the same start with the paper's integer SSD
// tracker and with sub-pixel KLT. Asserted, from the velocities of the log the run writes (log.csv):
//
// - "ω_x and ω_y are noisy, v_z and ω_z are not": ω_x, ω_y are driven by the invariants, ratios of
//   moments up to order 5 that amplify the points' errors, v_z by a_n and ω_z by α (order 2);
// - a sub-pixel tracker reduces that noise;
// - a partial occlusion during the motion: the hidden points are predicted, re-acquired when seen
//   again, and the servo converges; the whole object hidden: tracking lost, the arm stopped.
//
// The noise of a velocity component is the RMS of its second differences v(k+1) − 2 v(k) + v(k−1):
// a high-pass that removes the servo's own smooth (exponential) motion — its second difference is
// ~v/τ² with τ = 50 iterations, below 1e-4 of v — and keeps the measurement noise (white noise
// gets √6 times its σ). Two windows: the motion (iterations 10–120, the matching transient over,
// velocities still large) and the steady state (the last 100 iterations, all at least 50 after
// the convergence the controller reported). v_z is divided by Z* = 0.5 m to compare it with the
// rotations: v_z/Z is the relative rate of scale of the image, which a_n measures, as ω is the
// rate of the image's rotation.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "vservo/measurement/tracked_point_moment_measurement.hpp"
#include "vservo/runner/run_log.hpp"
#include "vservo/sil/closed_loop.hpp"
#include "vservo/sil/scenario_file.hpp"
#include "vservo/sil/scenario_measurement.hpp"
#include "vservo/sil/simulated_camera.hpp"

using namespace vservo;

namespace {

const std::string kScenarios = VSERVO_SCENARIO_DIR;
const std::string kTmp = VSERVO_TEST_TMP;

constexpr std::size_t kMotionFrom = 10;
constexpr std::size_t kMotionTo = 120;
constexpr std::size_t kSteadyLength = 100;

std::unique_ptr<sil::ClosedLoop> run(const sil::Scenario& scenario) {
  auto loop = std::make_unique<sil::ClosedLoop>(scenario);
  loop->run();
  return loop;
}

std::unique_ptr<sil::ClosedLoop> run(const std::string& file) { return run(sil::load_scenario(kScenarios + "/" + file)); }

// The columns of the run's log.csv, as vs-sim writes it, read back by name.
using LogColumns = std::map<std::string, std::vector<double>>;

LogColumns written_log(const sil::ClosedLoop& loop, const std::string& name) {
  const std::string path = kTmp + "/" + name + "_log.csv";
  {
    std::ofstream out(path);
    runner::write_run_csv(loop.records(), runner::feature_names(loop.feature_config()), out);
  }
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  std::stringstream h(line);
  for (std::string cell; std::getline(h, cell, ',');) header.push_back(cell);
  LogColumns columns;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::size_t k = 0;
    for (std::string cell; std::getline(row, cell, ',') && k < header.size(); ++k) {
      char* end = nullptr;
      columns[header[k]].push_back(std::strtod(cell.c_str(), &end));
    }
  }
  return columns;
}

// RMS of the second differences of x[from, to).
double high_pass_rms(const std::vector<double>& x, std::size_t from, std::size_t to) {
  double sum = 0.0;
  int n = 0;
  for (std::size_t k = from + 1; k + 1 < to; ++k) {
    const double d = x[k + 1] - 2.0 * x[k] + x[k - 1];
    sum += d * d;
    ++n;
  }
  return n > 0 ? std::sqrt(sum / n) : NAN;
}

struct Noise {
  double vz = 0.0;  // v_z / Z*, 1/s
  double wx = 0.0, wy = 0.0, wz = 0.0;  // rad/s
};

Noise noise(const LogColumns& log, std::size_t from, std::size_t to, double desired_depth) {
  Noise n;
  n.vz = high_pass_rms(log.at("vz"), from, to) / desired_depth;
  n.wx = high_pass_rms(log.at("wx"), from, to);
  n.wy = high_pass_rms(log.at("wy"), from, to);
  n.wz = high_pass_rms(log.at("wz"), from, to);
  return n;
}

struct TrackerRun {
  runner::RunSummary summary;
  Noise motion, steady;
};

TrackerRun run_tracker(const std::string& file, const std::string& name) {
  const auto loop = run(file);
  TrackerRun r;
  r.summary = loop->summary();
  const LogColumns log = written_log(*loop, name);
  const std::size_t n = log.at("wx").size();
  const double depth = loop->scenario().desired_pose.translation().z();
  REQUIRE(n >= kMotionTo);
  REQUIRE(n >= kSteadyLength);
  r.motion = noise(log, kMotionFrom, kMotionTo, depth);
  r.steady = noise(log, n - kSteadyLength, n, depth);
  // The steady window lies well after the reported convergence.
  CHECK(static_cast<int>(n - kSteadyLength) >= r.summary.converged_at + 50);
  return r;
}

void describe(const char* what, const Noise& n) {
  UNSCOPED_INFO(what << ": vz/Z* " << n.vz << " wx " << n.wx << " wy " << n.wy << " wz " << n.wz << "  wx/wz "
                     << n.wx / n.wz << " wy/wz " << n.wy / n.wz << " wx/vz " << n.wx / n.vz << " wy/vz "
                     << n.wy / n.vz);
}

// ω_x and ω_y at least `factor` times noisier than both v_z/Z* and ω_z.
void check_rotations_noisier(const Noise& n, double factor) {
  const double quiet = std::max(n.vz, n.wz);
  CHECK(n.wx >= factor * quiet);
  CHECK(n.wy >= factor * quiet);
}

}  // namespace

// Measured over seeds 1–5 of both scenarios (run.seed: the sensor noise), both windows, 20 in all:
// min(ω_x, ω_y) / max(v_z/Z*, ω_z) 2.37–5.43 (ω_x, ω_y over ω_z 2.4–6.8, over v_z/Z* 6.3–20);
// the shipped seed (5): SSD motion 3.03, steady 4.13, KLT motion 3.18, steady 3.18. Bound: 2,
// below the least of the 20 (2.37) and twice the 1 of equally noisy components.
// SSD over KLT, ω_x and ω_y: motion 12.1–28.3, steady 4.9–17.5 over the seeds (shipped: motion
// 15.8 and 16.0, steady 12.4 and 17.5). Bound: 4, below the least (4.9).
TEST_CASE("tracked_points_omega_x_omega_y_are_noisier_than_v_z_omega_z_and_klt_is_quieter_than_ssd", "[sil]") {
  const TrackerRun ssd = run_tracker("paper_2_3_points_ssd.yaml", "ssd");
  const TrackerRun klt = run_tracker("paper_2_3_points_klt.yaml", "klt");
  describe("SSD motion", ssd.motion);
  describe("SSD steady", ssd.steady);
  describe("KLT motion", klt.motion);
  describe("KLT steady", klt.steady);
  UNSCOPED_INFO("SSD/KLT wx, wy: motion " << ssd.motion.wx / klt.motion.wx << ", " << ssd.motion.wy / klt.motion.wy
                                          << "; steady " << ssd.steady.wx / klt.steady.wx << ", "
                                          << ssd.steady.wy / klt.steady.wy);
  REQUIRE(ssd.summary.converged);
  REQUIRE(klt.summary.converged);
  constexpr double kAxisFactor = 2.0;
  check_rotations_noisier(ssd.motion, kAxisFactor);
  check_rotations_noisier(ssd.steady, kAxisFactor);
  check_rotations_noisier(klt.motion, kAxisFactor);
  check_rotations_noisier(klt.steady, kAxisFactor);
  constexpr double kTrackerFactor = 4.0;
  CHECK(ssd.motion.wx >= kTrackerFactor * klt.motion.wx);
  CHECK(ssd.motion.wy >= kTrackerFactor * klt.motion.wy);
  CHECK(ssd.steady.wx >= kTrackerFactor * klt.steady.wx);
  CHECK(ssd.steady.wy >= kTrackerFactor * klt.steady.wy);
  // What the noise leaves of the pose over the seeds: SSD 1.2–5.6 mm and 0.33–0.66°, KLT
  // 0.14–0.38 mm and 0.021–0.044°.
  CHECK(klt.summary.final_translation_error_mm < 1.0);
  CHECK(klt.summary.final_rotation_error_deg < 0.15);
  CHECK(ssd.summary.final_translation_error_mm < 10.0);
  CHECK(ssd.summary.final_rotation_error_deg < 1.2);
}

// The run's desired picture (desired.png) is what a process servoing on image files is taught
// from (vs-tracker --desired-image): it must be the image the SIL's points were chosen in, pixel
// for pixel — after the reference was taught on it — so that the same corners, in the same order,
// are chosen from it. Rendering is deterministic (the noise seeded by the frame), so a second
// camera of the scenario renders that image again.
TEST_CASE("tracked_points_desired_picture_is_the_image_the_points_were_chosen_in", "[sil]") {
  const sil::Scenario scenario = sil::load_scenario(kScenarios + "/paper_2_3_points_klt.yaml");
  const sil::ClosedLoop loop(scenario);
  const cv::Mat1b picture = loop.pictures().desired_image;
  sil::SimulatedCamera camera(scenario, {});
  const cv::Mat1b rendered = camera.frame_at(scenario.desired_pose, -1).image;
  REQUIRE(picture.size() == rendered.size());
  CHECK(cv::countNonZero(picture != rendered) == 0);
  const auto servo = sil::scenario_measurement(scenario, camera);
  const auto* sil_points = dynamic_cast<const measurement::TrackedPointMomentMeasurement*>(servo.get());
  REQUIRE(sil_points != nullptr);
  const measurement::TrackedPointMomentCreation from_picture =
      measurement::TrackedPointMomentMeasurement::create(picture, scenario.tracker_camera, scenario.tracked_points);
  REQUIRE(from_picture.measurement);
  CHECK(from_picture.measurement->desired_points() == sil_points->desired_points());
}

// A card over a third of the points from iteration 30 to 80: the set is never lost, the hidden
// points are predicted meanwhile, every point is measured again after the card, and the servo
// converges as without it.
TEST_CASE("tracked_points_hidden_by_a_card_are_reacquired_and_the_servo_converges", "[sil]") {
  const auto loop = run("paper_2_3_points_occlusion.yaml");
  const runner::RunSummary s = loop->summary();
  const auto& records = loop->records();
  INFO(s.stop_reason << " after " << s.iterations << ", " << s.final_translation_error_mm << " mm "
                     << s.final_rotation_error_deg << " deg");
  REQUIRE(s.converged);
  REQUIRE(records.size() > 100);
  CHECK(std::all_of(records.begin(), records.end(), [](const runner::IterationRecord& r) { return r.measured; }));
  const int all = records.front().sites;
  int fewest_during = all;
  for (int k = 31; k <= 80; ++k) fewest_during = std::min(fewest_during, records[static_cast<std::size_t>(k)].sites);
  CHECK(fewest_during <= all * 3 / 4);  // measured: 13 of 22 (9 hidden)
  // Re-acquired within two images of the card's going (measured: the first image after it).
  for (std::size_t k = 83; k < records.size(); ++k) {
    INFO("iteration " << k);
    CHECK(records[k].sites == all);
  }
  CHECK(s.final_translation_error_mm < 1.0);
  CHECK(s.final_rotation_error_deg < 0.15);
}

// A card over the whole object: the point-set tracker loses the set, the measurement is invalid,
// TrackingStatus says lost, the controller raises tracking_lost and commands zero velocity.
TEST_CASE("tracked_points_all_hidden_lose_the_set_and_stop_the_arm_with_tracking_lost", "[sil]") {
  sil::Scenario scenario = sil::load_scenario(kScenarios + "/paper_2_3_points_klt.yaml");
  sil::OccluderSpec card;
  card.centre = Eigen::Vector3d(0.0, 0.0, 0.02);
  card.width = 0.5;
  card.height_extent = 0.5;
  card.grey = 90.0;
  card.from_iteration = 40;
  scenario.occluders.push_back(card);
  const auto loop = run(scenario);
  const auto& records = loop->records();
  REQUIRE(records.size() == 41);
  const runner::IterationRecord& last = records.back();
  CHECK(loop->summary().stop_reason == "fault: tracking lost");
  CHECK(last.fault == protocol::FaultCode::tracking_lost);
  CHECK_FALSE(last.measured);
  CHECK(last.velocity.isZero());
  CHECK(std::all_of(records.begin(), records.end() - 1, [](const runner::IterationRecord& r) { return r.measured; }));
}
