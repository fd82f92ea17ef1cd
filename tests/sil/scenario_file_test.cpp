// Scenario files: the shipped scenarios parse and describe the experiments they claim (paper
// §2.2.1, §2.2.2), defaults fill what a file leaves out, and every kind of bad file is refused
// with an error that names the file and the field.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <catch2/catch.hpp>

#include "vservo/common/se3.hpp"
#include "vservo/sil/scenario_arm.hpp"
#include "vservo/sil/scenario_file.hpp"

using namespace vservo;
using vservo::sil::load_scenario;
using vservo::sil::ScenarioError;

namespace {

const std::string kScenarios = VSERVO_SCENARIO_DIR;
const std::string kTmp = VSERVO_TEST_TMP;
constexpr double kRadToDeg = 180.0 / M_PI;

const char* kMinimal =
    "%YAML:1.0\n---\n"
    "desired_pose: [0, 0, 0.5, 0, 0, 0]\n"
    "initial_pose: [0.01, 0, 0.6, 0, 0, 10]\n";

std::string write_file(const std::string& name, const std::string& text) {
  const std::string path = kTmp + "/" + name;
  std::ofstream(path) << text;
  return path;
}

// The error message of loading `body` (appended to the minimal file's poses), from a file named
// after the test case: CTest runs the cases in parallel, each must write its own.
std::string error_of(const std::string& body, const std::string& poses = kMinimal) {
  const std::string path = write_file("bad_" + Catch::getResultCapture().getCurrentTestName() + ".yaml", poses + body);
  try {
    load_scenario(path);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "(no error)";
}

// Camera displacement between two cMo poses: c*Mc.
Pose<double> displacement(const sil::Scenario& s) { return s.desired_pose * s.initial_pose.inverse(); }

double angle_deg(const Eigen::Matrix3d& r) { return theta_u(r).norm() * kRadToDeg; }

// Angle between the optical axes of the initial and desired cameras: the out-of-image-plane part
// of the rotation (a rotation about the optical axis leaves it unchanged).
double optical_axis_tilt_deg(const Pose<double>& cdMc) {
  return std::acos(std::clamp(cdMc.linear()(2, 2), -1.0, 1.0)) * kRadToDeg;
}

}  // namespace

TEST_CASE("every_shipped_scenario_parses") {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kScenarios)) {
    if (entry.path().extension() != ".yaml") continue;
    INFO(entry.path());
    CHECK_NOTHROW(load_scenario(entry.path().string()));
    ++count;
  }
  CHECK(count >= 4);
}

TEST_CASE("paper_2_2_1_scenario_has_a_very_large_displacement") {
  const sil::Scenario s = load_scenario(kScenarios + "/paper_2_2_1_complex_object.yaml");
  const Pose<double> d = displacement(s);
  // Paper §2.2.1's "very large" displacement: at least 15 cm and 45°, of which at least 25° out of the image plane.
  CHECK(d.translation().norm() >= 0.15);
  CHECK(angle_deg(d.linear()) >= 45.0);
  CHECK(optical_axis_tilt_deg(d) >= 25.0);
  CHECK(s.object.shape == sil::ShapeKind::complex);
  CHECK(s.measurement == sil::MeasurementKind::dense);
}

TEST_CASE("paper_2_2_2_scenario_has_the_papers_errors") {
  const sil::Scenario s = load_scenario(kScenarios + "/paper_2_2_2_calibration_errors.yaml");
  CHECK(s.tracker_camera.px == Approx(1.25 * s.camera.px));  // 25 % on the focal length
  CHECK(s.tracker_camera.py == Approx(1.25 * s.camera.py));
  CHECK(std::hypot(s.tracker_camera.u0 - s.camera.u0, s.tracker_camera.v0 - s.camera.v0) >= 20.0);  // 20 px
  CHECK(s.desired_pose.translation().z() == Approx(0.5));
  CHECK(s.told_desired_depth() == Approx(0.8));  // Ẑ* = 0.8 m for Z* = 0.5 m
  const sil::LightingPhase first = s.lighting_at(0);
  CHECK((first.gain != s.desired_lighting.gain || first.offset != s.desired_lighting.offset));
}

TEST_CASE("a_minimal_scenario_takes_the_documented_defaults") {
  const sil::Scenario s = load_scenario(write_file("minimal.yaml", kMinimal));
  CHECK(s.object.shape == sil::ShapeKind::complex);
  CHECK(s.measurement == sil::MeasurementKind::dense);
  CHECK(s.camera.px == 600.0);
  CHECK(s.tracker_camera.px == s.camera.px);  // the tracker's model defaults to the true camera
  CHECK(s.told_desired_depth() == Approx(0.5));  // Ẑ* defaults to the true Z*
  CHECK(s.controller.period_ms == 20);
  CHECK(s.binarization.otsu);
  CHECK(s.lighting.size() == 1);
  CHECK(s.initial_pose.translation().x() == Approx(0.01));
  CHECK(angle_deg(s.initial_pose.linear()) == Approx(10.0));
}

TEST_CASE("lighting_phases_apply_from_their_iteration") {
  const sil::Scenario s = load_scenario(write_file(
      "lighting.yaml", std::string(kMinimal) +
                           "scene:\n  lighting:\n    - { gain: 0.5 }\n    - { from_iteration: 10, gain: 2.0 }\n"));
  CHECK(s.lighting_at(0).gain == 0.5);
  CHECK(s.lighting_at(9).gain == 0.5);
  CHECK(s.lighting_at(10).gain == 2.0);
  CHECK(s.lighting_at(1000).gain == 2.0);
}

TEST_CASE("scenario_errors_name_the_file_and_the_field") {
  using Catch::Matchers::Contains;
  CHECK_THAT(error_of("", "%YAML:1.0\n---\ninitial_pose: [0, 0, 0.5, 0, 0, 0]\n"),
             Contains("bad_scenario_errors_name_the_file_and_the_field.yaml") && Contains("desired_pose") && Contains("required"));
  CHECK_THAT(error_of("controller:\n  gain: -1\n"), Contains("controller.gain") && Contains("-1"));
  CHECK_THAT(error_of("controler:\n  gain: 1\n"), Contains("controler: unknown field"));
  CHECK_THAT(error_of("controller:\n  gian: 1\n"), Contains("controller.gian: unknown field"));
  CHECK_THAT(error_of("controller:\n  interaction: median\n"),
             Contains("controller.interaction") && Contains("desired, current, mean"));
  CHECK_THAT(error_of("camera: { px: fast }\n"), Contains("camera.px: must be a number"));
  CHECK_THAT(error_of("camera: { distortion: [0.1, 0.2] }\n"), Contains("camera.distortion: must hold 4 to 5"));
  CHECK_THAT(error_of("object: { shape: polygon }\n"), Contains("object.vertices: is required"));
  CHECK_THAT(error_of("object: { shape: polygon, vertices: [0, 0, 1, 0, 1] }\n"), Contains("object.vertices"));
  CHECK_THAT(error_of("controller: { first_invariant: c3 }\n"), Contains("controller.second_invariant"));
  CHECK_THAT(error_of("run: { stop_when_converged: maybe }\n"), Contains("run.stop_when_converged"));
  CHECK_THAT(error_of("scene:\n  lighting:\n    - { gain: 1 }\n    - { from_iteration: 5 }\n    - { from_iteration: 3 }\n"),
             Contains("scene.lighting[2].from_iteration"));
  CHECK_THAT(error_of("", "%YAML:1.0\n---\ndesired_pose: [0, 0, -0.5, 0, 0, 0]\ninitial_pose: [0, 0, 0.5, 0, 0, 0]\n"),
             Contains("desired_pose") && Contains("in front of the camera"));
  CHECK_THAT(error_of("", "%YAML:1.0\n---\ndesired_pose: [0, 0, 0.5, 0, 0]\ninitial_pose: [0, 0, 0.5, 0, 0, 0]\n"),
             Contains("desired_pose: must hold 6 numbers, got 5"));
}

TEST_CASE("a_period_the_arms_command_watchdog_would_cut_is_refused") {
  using Catch::Matchers::Contains;
  const std::string path = write_file("slow_period.yaml", std::string(kMinimal) + "controller: { period_ms: 250 }\n");
  const sil::Scenario slow = load_scenario(path);
  std::string error = "(no error)";
  try {
    sil::scenario_arm(slow);
  } catch (const ScenarioError& e) {
    error = e.what();
  }
  CHECK_THAT(error, Contains("slow_period.yaml") && Contains("controller.period_ms: 250") && Contains("command_timeout"));
  const std::string fast = write_file("fast_period.yaml", std::string(kMinimal) + "controller: { period_ms: 240 }\n");
  CHECK_NOTHROW(sil::scenario_arm(load_scenario(fast)));
}

TEST_CASE("unreadable_scenario_files_are_refused") {
  using Catch::Matchers::Contains;
  CHECK_THROWS_WITH(load_scenario(kTmp + "/no-such-file.yaml"), Contains("no-such-file.yaml"));
  CHECK_THROWS_AS(load_scenario(write_file("garbage.yaml", "%YAML:1.0\n---\n: : [ }\n")), ScenarioError);
}

TEST_CASE("a_lighting_ramp_goes_linearly_from_the_previous_phase") {
  const sil::Scenario s = load_scenario(write_file(
      "ramp.yaml", std::string(kMinimal) +
                       "scene:\n  lighting:\n    - { gain: 1.0, offset: 0 }\n"
                       "    - { from_iteration: 10, gain: 0.5, offset: 30, ramp_iterations: 4 }\n"));
  CHECK(s.lighting_at(9).gain == 1.0);
  // Iterations 10…13 are the ramp's: 1/5, 2/5, 3/5, 4/5 of the way; 14 is the phase's own.
  CHECK(s.lighting_at(10).gain == Approx(0.9));
  CHECK(s.lighting_at(11).offset == Approx(12.0));
  CHECK(s.lighting_at(13).gain == Approx(0.6));
  CHECK(s.lighting_at(14).gain == 0.5);
  CHECK(s.lighting_at(14).offset == 30.0);
}

TEST_CASE("the_paper_3_scenarios_start_far_enough_and_say_what_moves") {
  const sil::Scenario s = load_scenario(kScenarios + "/paper_3_pose_positioning.yaml");
  CHECK(s.measurement == sil::MeasurementKind::pose);
  CHECK(s.model.object == sim::scene::SceneObject::box);
  // The large displacement the positioning experiment claims: at least 15 cm and 40°.
  const Pose<double> cdMc = displacement(s);
  CHECK(cdMc.translation().norm() >= 0.15);
  CHECK(angle_deg(cdMc.linear()) >= 40.0);
  const sil::Scenario occluded = load_scenario(kScenarios + "/paper_3_pose_occlusion_lighting.yaml");
  CHECK(occluded.boards.size() >= 2);
  CHECK(occluded.lighting.size() >= 2);
}

TEST_CASE("pose_scenario_sections_are_checked") {
  using Catch::Matchers::Contains;
  const std::string pose = "measurement: pose\n";
  CHECK_THAT(error_of(pose + "object: { shape: complex }\n"), Contains("object") && Contains("model.object"));
  CHECK_THAT(error_of("model: { object: box }\n"), Contains("model") && Contains("pose only"));
  CHECK_THAT(error_of(pose + "model: { object: sphere }\n"), Contains("model.object"));
  CHECK_THAT(error_of(pose + "model: { initialisation_error: [0.1, 0, 0, 0, 0, 0] }\n"),
             Contains("initialisation_error"));
  CHECK_THAT(error_of(pose + "scene: { occluders: [ { width: 0.1 } ] }\n"), Contains("scene.boards"));
  CHECK_THAT(error_of("scene: { boards: [ { width: 100 } ] }\n"), Contains("pose scenarios"));
  CHECK_THAT(error_of(pose + "scene: { boards: [ { from_iteration: 10, to_iteration: 5 } ] }\n"),
             Contains("boards[0].to_iteration"));
  CHECK_THAT(error_of(pose + "camera: { distortion: [0.1, 0, 0, 0] }\n"), Contains("camera") && Contains("pinhole"));
  CHECK_THAT(error_of("motion: { kind: teleport }\n"), Contains("motion.kind"));
  CHECK_THAT(error_of("motion: { kind: conveyor, velocity: [3, 0, 0] }\n"), Contains("motion.velocity"));
}

TEST_CASE("a_scenario_file_that_makes_opencv_throw_a_standard_exception_is_a_scenario_error") {
  // OpenCV 4.6's parser throws std::length_error, not cv::Exception, on this file; the scenario
  // reader gives its own error all the same.
  const std::string path = write_file("length_error.yaml", "%YAML:1.0\na:\n f:2\n :");
  try {
    load_scenario(path);
    FAIL("accepted a malformed scenario file");
  } catch (const ScenarioError& e) {
    CHECK_THAT(e.what(), Catch::Matchers::StartsWith(path) && Catch::Matchers::Contains("not a readable YAML file"));
  }
}

TEST_CASE("tracked_points_scenario_fields_are_checked") {
  using Catch::Matchers::Contains;
  const std::string tracked = "measurement: tracked_points\n";
  const std::string blobs = "object: { texture: { pattern: blobs } }\n";
  CHECK_THAT(error_of(tracked), Contains("object.texture: is required for measurement: tracked_points"));
  CHECK_THAT(error_of(blobs), Contains("object.texture: is for measurement: tracked_points"));
  CHECK_THAT(error_of(tracked + "object: { texture: { pattern: marble } }\n"),
             Contains("object.texture.pattern") && Contains("none, blobs, checkerboard, image"));
  CHECK_THAT(error_of(tracked + "object: { texture: { pattern: image } }\n"),
             Contains("object.texture.file: is required for pattern image"));
  CHECK_THAT(error_of(tracked + "object: { texture: { pattern: blobs, texel_size: 0 } }\n"),
             Contains("object.texture.texel_size"));
  CHECK_THAT(error_of(tracked + "object: { texture: { pattern: blobs, square_size: 0.01 } }\n"),
             Contains("object.texture.square_size: is for pattern checkerboard only"));
  CHECK_THAT(error_of(tracked + "object: { shape: bitmap, bitmap_file: a.png, texture: { pattern: blobs } }\n"),
             Contains("object.texture: is for polygon shapes"));
  CHECK_THAT(error_of(tracked + blobs + "tracked_points: { detector: fast }\n"),
             Contains("tracked_points.detector") && Contains("harris, shi_tomasi"));
  CHECK_THAT(error_of(tracked + blobs + "tracked_points: { tracker: ssd, window_size: 21 }\n"),
             Contains("tracked_points.window_size: is a KLT parameter"));
  CHECK_THAT(error_of(tracked + blobs + "tracked_points: { count: 2 }\n"), Contains("tracked_points.count"));
  CHECK_THAT(error_of(tracked + blobs + "tracked_points: { block_size: 4 }\n"),
             Contains("tracked_points.block_size") && Contains("odd"));
  CHECK_THAT(error_of(tracked + blobs + "tracked_points: { tracker: ssd, search_radius: 0 }\n"),
             Contains("tracked_points.search_radius"));
  CHECK_THAT(error_of(tracked + blobs + "tracked_points: { countt: 20 }\n"), Contains("tracked_points.countt: unknown field"));
  CHECK_THAT(error_of(tracked + blobs + "points: { pixel_noise: 0.1 }\n"), Contains("points: is for measurement: points"));
  CHECK_THAT(error_of("tracked_points: { count: 20 }\n"), Contains("tracked_points: is for measurement: tracked_points only"));
  const sil::Scenario s = load_scenario(kScenarios + "/paper_2_3_points_ssd.yaml");
  CHECK(s.measurement == sil::MeasurementKind::tracked_points);
  CHECK(s.tracked_points.tracker.tracking.method == points::TrackingMethod::ssd);
  CHECK(s.tracked_points.detection.response == points::CornerResponse::harris);
  CHECK(s.object.texture.pattern == sil::TexturePattern::blobs);
  const sil::Scenario k = load_scenario(kScenarios + "/paper_2_3_points_klt.yaml");
  CHECK(k.tracked_points.tracker.tracking.method == points::TrackingMethod::klt);
  CHECK((k.initial_pose.matrix() - s.initial_pose.matrix()).norm() == 0.0);  // the same start
}
