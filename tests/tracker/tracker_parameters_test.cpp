// The tracker's YAML parameter file: defaults, every key, and the errors.
#include <cstdio>
#include <fstream>
#include <string>

#include <catch2/catch.hpp>

#include "vservo/tracker/tracker_parameters.hpp"

using namespace vservo::tracker;

namespace {

std::string write_file(const std::string& name, const std::string& text) {
  const std::string path = std::string(VSERVO_TEST_TMP) + "/" + name;
  std::ofstream(path) << text;
  return path;
}

}  // namespace

TEST_CASE("defaults_are_visps_moving_edge_defaults") {
  const TrackerParameters p;
  REQUIRE(p.mask_size == 5);
  REQUIRE(p.mask_count == 180);
  REQUIRE(p.range == 4);
  REQUIRE(p.mu1 == 0.5);
  REQUIRE(p.mu2 == 0.5);
  REQUIRE(p.sample_step == 10);
  REQUIRE_NOTHROW(validate(p));
}

TEST_CASE("every_key_is_read_and_absent_keys_keep_their_default") {
  const std::string path = write_file("all_keys.yaml",
                                      "%YAML:1.0\n---\nmask_size: 7\nmask_count: 90\nrange: 7\nthreshold: 15.5\n"
                                      "mu1: 0.4\nmu2: 0.6\nsample_step: 4\nangle_appear_deg: 65\n"
                                      "angle_disappear_deg: 75\nnear_clip: 0.05\nfar_clip: 3\n");
  const TrackerParameters p = load_tracker_parameters(path);
  REQUIRE(p.mask_size == 7);
  REQUIRE(p.mask_count == 90);
  REQUIRE(p.range == 7);
  REQUIRE(p.threshold == 15.5);
  REQUIRE(p.mu1 == 0.4);
  REQUIRE(p.mu2 == 0.6);
  REQUIRE(p.sample_step == 4);
  REQUIRE(p.angle_appear_deg == 65.0);
  REQUIRE(p.angle_disappear_deg == 75.0);
  REQUIRE(p.near_clip == 0.05);
  REQUIRE(p.far_clip == 3.0);
  const TrackerParameters q = load_tracker_parameters(write_file("some_keys.yaml", "%YAML:1.0\n---\nrange: 9\n"));
  REQUIRE(q.range == 9);
  REQUIRE(q.sample_step == TrackerParameters{}.sample_step);
}

TEST_CASE("hybrid_keys_are_read_and_edge_only_is_the_default") {
  REQUIRE(TrackerParameters{}.features == FeatureSet::edge);
  const std::string path = write_file("hybrid.yaml",
                                      "%YAML:1.0\n---\nfeatures: hybrid\nedge_weight: 2\npoint_weight: 0.5\n"
                                      "min_face_points: 8\nmax_face_points: 20\npoint_spacing_px: 6\n"
                                      "point_min_gradient: 4.5\n");
  const TrackerParameters p = load_tracker_parameters(path);
  REQUIRE(p.features == FeatureSet::hybrid);
  REQUIRE(p.edge_weight == 2.0);
  REQUIRE(p.point_weight == 0.5);
  REQUIRE(p.min_face_points == 8);
  REQUIRE(p.max_face_points == 20);
  REQUIRE(p.point_spacing_px == 6.0);
  REQUIRE(p.point_min_gradient == 4.5);
}

TEST_CASE("invalid_hybrid_values_are_errors_naming_the_key") {
  REQUIRE_THROWS_WITH(load_tracker_parameters(write_file("features.yaml", "%YAML:1.0\n---\nfeatures: klt\n")),
                      Catch::Contains("'features' must be edge or hybrid"));
  REQUIRE_THROWS_WITH(load_tracker_parameters(write_file("features_n.yaml", "%YAML:1.0\n---\nfeatures: 1\n")),
                      Catch::Contains("'features' must be edge or hybrid"));
  REQUIRE_THROWS_WITH(load_tracker_parameters(write_file("pw.yaml", "%YAML:1.0\n---\npoint_weight: 0\n")),
                      Catch::Contains("point_weight must be in (0, 100]"));
  REQUIRE_THROWS_WITH(load_tracker_parameters(write_file("ew.yaml", "%YAML:1.0\n---\nedge_weight: -1\n")),
                      Catch::Contains("edge_weight must be in (0, 100]"));
  REQUIRE_THROWS_WITH(
      load_tracker_parameters(write_file("counts.yaml", "%YAML:1.0\n---\nmin_face_points: 20\nmax_face_points: 10\n")),
      Catch::Contains("max_face_points must be in [min_face_points, 1000]"));
  REQUIRE_THROWS_WITH(load_tracker_parameters(write_file("spacing.yaml", "%YAML:1.0\n---\npoint_spacing_px: 0.5\n")),
                      Catch::Contains("point_spacing_px must be in [1, 100]"));
  REQUIRE_THROWS_WITH(load_tracker_parameters(write_file("gradient.yaml", "%YAML:1.0\n---\npoint_min_gradient: -1\n")),
                      Catch::Contains("point_min_gradient must be in [0, 255]"));
}

TEST_CASE("unknown_key_is_an_error_naming_it") {
  const std::string path = write_file("unknown.yaml", "%YAML:1.0\n---\nrange: 7\nsample_stepp: 4\n");
  REQUIRE_THROWS_WITH(load_tracker_parameters(path), Catch::Contains("unknown key 'sample_stepp'"));
}

TEST_CASE("invalid_values_are_errors") {
  REQUIRE_THROWS_AS(load_tracker_parameters(write_file("even.yaml", "%YAML:1.0\n---\nmask_size: 4\n")),
                    TrackerParameterError);
  REQUIRE_THROWS_AS(load_tracker_parameters(write_file("text.yaml", "%YAML:1.0\n---\nrange: wide\n")),
                    TrackerParameterError);
  REQUIRE_THROWS_AS(load_tracker_parameters(write_file("frac.yaml", "%YAML:1.0\n---\nsample_step: 2.5\n")),
                    TrackerParameterError);
  REQUIRE_THROWS_AS(
      load_tracker_parameters(write_file("angles.yaml", "%YAML:1.0\n---\nangle_appear_deg: 80\nangle_disappear_deg: 70\n")),
      TrackerParameterError);
  REQUIRE_THROWS_AS(load_tracker_parameters(write_file("clip.yaml", "%YAML:1.0\n---\nnear_clip: 2\nfar_clip: 1\n")),
                    TrackerParameterError);
  REQUIRE_THROWS_AS(load_tracker_parameters(std::string(VSERVO_TEST_TMP) + "/missing.yaml"), TrackerParameterError);
}

TEST_CASE("a_parameter_file_that_makes_opencv_throw_a_standard_exception_is_a_parameter_error") {
  // OpenCV 4.6's parser throws std::length_error, not cv::Exception, on this file; the parameter
  // reader gives its own error all the same.
  CHECK_THROWS_AS(load_tracker_parameters(write_file("length_error.yaml", "%YAML:1.0\na:\n f:2\n :")),
                  TrackerParameterError);
}
