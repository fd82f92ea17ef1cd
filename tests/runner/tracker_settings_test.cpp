// vs-tracker's settings file: what write_tracker_settings writes (vs-sim's tracker.yaml) reads back
// into the same settings, and a settings file that cannot work says which field is wrong.
#include <fstream>
#include <sstream>

#include <catch2/catch.hpp>

#include "vservo/points/point_set_tracker_parameters.hpp"
#include "vservo/process/tracker_settings.hpp"

using namespace vservo;

namespace {

// Each test case writes files of its own names: CTest runs the cases in parallel.
std::string write_file(const std::string& name, const std::string& text) {
  const std::string path = std::string(VSERVO_TEST_TMP) + "/" + name;
  std::ofstream(path) << text;
  return path;
}

}  // namespace

TEST_CASE("tracker_settings_read_back_what_was_written") {
  process::TrackerSettings s;
  s.camera.px = 750.125;
  s.camera.u0 = 299.5;
  s.camera.distortion = {0.01, -0.002, 0.0, 0.0};
  s.binarization.graded = false;
  s.binarization.otsu = false;
  s.binarization.threshold = 101;
  s.binarization.dark_object = true;
  s.controller.desired_depth = 0.8;
  s.controller.gain_at_zero = 1.7;
  s.controller.gain_at_infinity = 0.3;
  s.controller.gain_slope = 12.0;
  s.controller.max_linear_speed = 0.25;
  s.controller.max_angular_speed = 1.6;
  s.controller.moment_law = runner::MomentLawChoice::decoupled;  // the law the next three belong to
  s.controller.interaction_model = 0;
  s.controller.first_invariant = 6;
  s.controller.second_invariant = 7;
  s.controller.feed_forward = true;  // not the default
  s.controller.convergence_threshold = 3e-4;
  s.controller.period_ms = 10;
  s.run.max_iterations = 1234;
  s.run.extra_iterations = 50;
  std::ostringstream text;
  process::write_tracker_settings(s, "a test", text);
  const process::TrackerSettings r = process::load_tracker_settings(write_file("round_trip.yaml", text.str()));
  CHECK(r.camera.px == s.camera.px);
  CHECK(r.camera.u0 == s.camera.u0);
  CHECK(r.camera.distortion == s.camera.distortion);
  CHECK_FALSE(r.binarization.graded);
  CHECK_FALSE(r.binarization.otsu);
  CHECK(r.binarization.threshold == 101);
  CHECK(r.binarization.dark_object);
  CHECK(r.controller.desired_depth == 0.8);
  CHECK(r.controller.gain_at_zero == 1.7);
  CHECK(r.controller.gain_at_infinity == 0.3);
  CHECK(r.controller.gain_slope == 12.0);
  CHECK(r.controller.max_linear_speed == 0.25);
  CHECK(r.controller.max_angular_speed == 1.6);
  CHECK(r.controller.moment_law == runner::MomentLawChoice::decoupled);
  CHECK(r.controller.interaction_model == 0);
  CHECK(r.controller.first_invariant == 6);
  CHECK(r.controller.second_invariant == 7);
  CHECK(r.controller.feed_forward);
  CHECK(r.controller.convergence_threshold == 3e-4);
  CHECK(r.controller.period_ms == 10);
  CHECK(r.run.max_iterations == 1234);
  CHECK(r.run.extra_iterations == 50);
  CHECK(r.measurement == process::TrackerMeasurement::dense);
}

TEST_CASE("tracker_settings_errors_name_the_file_and_the_field") {
  const auto error_of = [](const std::string& text) {
    try {
      process::load_tracker_settings(write_file("bad.yaml", "%YAML:1.0\n---\n" + text));
    } catch (const SettingsError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK_THAT(error_of("controller: { gain: 1 }\n"), Catch::Contains("bad.yaml: controller.desired_depth: is required"));
  CHECK_THAT(error_of("controller: { desired_depth: 0.5, gain: 0 }\n"), Catch::Contains("controller.gain: must be in"));
  CHECK_THAT(error_of("measurement: pose\n"), Catch::Contains("pose.model: is required"));
  CHECK_THAT(error_of("measurement: points\ncontroller: { desired_depth: 0.5 }\n"), Catch::Contains("measurement: points") && Catch::Contains("tracked_points"));
  CHECK_THAT(error_of("controller: { desired_depth: 0.5 }\nrun: { max_iteration: 3 }\n"),
             Catch::Contains("run.max_iteration: unknown field"));
  CHECK_THAT(error_of("controller: { desired_depth: 0.5, first_invariant: c6 }\n"),
             Catch::Contains("controller.second_invariant: give both"));
}

TEST_CASE("tracker_settings_keep_the_plane_pose_law_and_name_no_decoupled_features_for_it") {
  process::TrackerSettings s;
  s.controller.moment_law = runner::MomentLawChoice::plane_pose;
  s.controller.desired_depth = 0.5;  // required for dense moments
  std::ostringstream text;
  process::write_tracker_settings(s, "a test", text);
  CHECK(text.str().find("moment_law: plane_pose") != std::string::npos);
  // Naming an interaction model or invariants would select the decoupled law on reading back.
  CHECK(text.str().find("interaction:") == std::string::npos);
  CHECK(text.str().find("first_invariant:") == std::string::npos);
  const process::TrackerSettings r = process::load_tracker_settings(write_file("plane_pose.yaml", text.str()));
  CHECK(r.controller.moment_law == runner::MomentLawChoice::plane_pose);
}

TEST_CASE("a_settings_file_that_makes_opencv_throw_a_standard_exception_is_a_settings_error") {
  // OpenCV 4.6's parser throws std::length_error, not cv::Exception, on this file; the settings
  // reader gives its own error all the same.
  const std::string path = write_file("length_error.yaml", "%YAML:1.0\na:\n f:2\n :");
  CHECK_THROWS_AS(process::load_tracker_settings(path), SettingsError);
}

TEST_CASE("tracker_settings_of_tracked_points_read_back_what_was_written") {
  process::TrackerSettings s;
  s.measurement = process::TrackerMeasurement::tracked_points;
  s.controller.desired_depth = 0.5;
  s.tracked_points.tracker = points::point_set_defaults(points::TrackingMethod::ssd);
  s.tracked_points.tracker.tracking.ssd.half_window = 5;
  s.tracked_points.tracker.tracking.ssd.search_radius = 9;
  s.tracked_points.tracker.templates = points::TemplateSource::previous_image;
  s.tracked_points.detection.response = points::CornerResponse::shi_tomasi;
  s.tracked_points.detection.max_corners = 40;
  s.tracked_points.detection.quality_level = 0.02;
  s.tracked_points.detection.min_distance_px = 12.5;
  s.tracked_points.min_points = 12;
  std::ostringstream text;
  process::write_tracker_settings(s, "tracked points", text);
  const process::TrackerSettings r = process::load_tracker_settings(write_file("tracked.yaml", text.str()));
  INFO(text.str());
  CHECK(r.measurement == process::TrackerMeasurement::tracked_points);
  const measurement::TrackedPointSettings& t = r.tracked_points;
  CHECK(t.tracker.tracking.method == points::TrackingMethod::ssd);
  CHECK(t.tracker.tracking.ssd.half_window == 5);
  CHECK(t.tracker.tracking.ssd.search_radius == 9);
  CHECK(t.tracker.ransac_threshold_px == 1.5);
  CHECK(t.tracker.templates == points::TemplateSource::previous_image);
  CHECK(t.detection.response == points::CornerResponse::shi_tomasi);
  CHECK(t.detection.max_corners == 40);
  CHECK(t.detection.quality_level == 0.02);
  CHECK(t.detection.min_distance_px == 12.5);
  CHECK(t.min_points == 12);
}

TEST_CASE("tracker_settings_of_tracked_points_name_the_wrong_field") {
  const auto error_of = [](const std::string& text) {
    try {
      process::load_tracker_settings(
          write_file("bad_tracked_points.yaml", "%YAML:1.0\n---\nmeasurement: tracked_points\ncontroller: { desired_depth: 0.5 }\n" + text));
    } catch (const SettingsError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK(error_of("") == "no error");
  CHECK_THAT(error_of("tracked_points: { tracker: orb }\n"),
             Catch::Contains("tracked_points.tracker") && Catch::Contains("ssd, klt"));
  CHECK_THAT(error_of("tracked_points: { tracker: klt, half_window: 5 }\n"),
             Catch::Contains("tracked_points.half_window: is an SSD parameter"));
  CHECK_THAT(error_of("tracked_points: { window_size: 20 }\n"),
             Catch::Contains("tracked_points.window_size") && Catch::Contains("odd"));
  CHECK_THAT(error_of("tracked_points: { count: 10, min_points: 20 }\n"),
             Catch::Contains("tracked_points.min_points: must not exceed count"));
}
