// Camera files as OpenCV's calibration sample writes them; every bad or missing field gives an
// error that names it.
#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>

#include "vservo/host/camera_intrinsics.hpp"

using namespace vservo;

namespace {

std::string write_file(const std::string& name, const std::string& text) {
  const std::string path = std::string(std::getenv("TMPDIR") ? std::getenv("TMPDIR") : "/tmp") + "/vservo_" + name;
  std::ofstream(path) << text;
  return path;
}

const char* kGood = R"(%YAML:1.0
---
image_width: 640
image_height: 480
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 612.5, 0., 321.25, 0., 610.0, 238.75, 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 5
   cols: 1
   dt: d
   data: [ -0.1, 0.02, 0., 0., 0. ]
)";

std::string replace(std::string text, const std::string& from, const std::string& to) {
  text.replace(text.find(from), from.size(), to);
  return text;
}

}  // namespace

TEST_CASE("camera_file_from_opencv_calibration_loads", "[host][camera]") {
  const CameraIntrinsics c = load_camera_intrinsics(write_file("good.yaml", kGood));
  CHECK(c.px == 612.5);
  CHECK(c.py == 610.0);
  CHECK(c.u0 == 321.25);
  CHECK(c.v0 == 238.75);
  CHECK(c.width == 640);
  CHECK(c.height == 480);
  CHECK(c.has_distortion());
  CHECK(c.normalised_x(321.25 + 612.5) == Approx(1.0));
}

TEST_CASE("camera_file_round_trips_through_save", "[host][camera]") {
  CameraIntrinsics c;
  c.px = 800.0;
  c.v0 = 200.0;
  const std::string path = write_file("saved.yaml", "");
  save_camera_intrinsics(c, path);
  const CameraIntrinsics back = load_camera_intrinsics(path);
  CHECK(back.px == 800.0);
  CHECK(back.v0 == 200.0);
  CHECK_FALSE(back.has_distortion());
}

TEST_CASE("camera_file_errors_name_the_field", "[host][camera]") {
  struct Case {
    std::string text;
    std::string field;
  };
  const Case cases[] = {
      {replace(kGood, "image_width: 640\n", ""), "image_width"},
      {replace(kGood, "image_height: 480", "image_height: -3"), "image_height"},
      {replace(kGood, "image_height: 480", "image_height: abc"), "image_height"},
      {replace(kGood, "camera_matrix:", "camera_matrixx:"), "camera_matrix"},
      {replace(kGood, "612.5, 0., 321.25", "-612.5, 0., 321.25"), "camera_matrix"},
      {replace(kGood, "rows: 5", "rows: 6"), "distortion_coefficients"},
      {replace(kGood, "distortion_coefficients:", "distortion:"), "distortion_coefficients"},
  };
  for (const auto& c : cases) {
    INFO(c.field);
    try {
      load_camera_intrinsics(write_file("bad.yaml", c.text));
      FAIL("accepted a bad camera file");
    } catch (const CameraFileError& e) {
      CHECK_THAT(e.what(), Catch::Matchers::Contains(c.field));
    }
  }
  CHECK_THROWS_AS(load_camera_intrinsics("/nonexistent/camera.yaml"), CameraFileError);
  CHECK_THROWS_AS(load_camera_intrinsics(write_file("garbage.yaml", "{{{ not yaml")), CameraFileError);
}

TEST_CASE("implausible_finite_cameras_are_refused_naming_the_value", "[host][camera]") {
  // Finite but no camera anyone has: a 1 px focal length (a field of view of 179.8°), one of
  // 10⁷ px (0.004°), a principal point far outside the image or in normalised units, pixels three
  // times as wide as high. The limits: 170° ≥ field of view ≥ 0.01°, aspect 1:2 … 2:1, principal
  // point in the image; the default camera and the paper's 20 px shifts pass.
  CHECK(camera_problem(CameraIntrinsics{}).field.empty());
  const auto problem = [](void (*change)(CameraIntrinsics&)) {
    CameraIntrinsics c;
    change(c);
    return camera_problem(c);
  };
  CHECK(problem([](CameraIntrinsics& c) {
    c.u0 += 20.0;
    c.v0 -= 20.0;
  }).field.empty());
  CHECK(problem([](CameraIntrinsics& c) { c.px = c.py = 1.0; }).what.find("above 170°") != std::string::npos);
  CHECK(problem([](CameraIntrinsics& c) { c.px = c.py = 28.5; }).field.empty());  // 170.0° over 640 px: 28.0
  CHECK(problem([](CameraIntrinsics& c) { c.px = c.py = 1e7; }).what.find("below 0.01°") != std::string::npos);
  CHECK(problem([](CameraIntrinsics& c) { c.py = c.px / 3.0; }).field == "py");
  CHECK(problem([](CameraIntrinsics& c) { c.u0 = 5000.0; }).field == "principal_point");
  CHECK(problem([](CameraIntrinsics& c) {
    c.u0 = 0.5;
    c.v0 = 0.5;
  }).field.empty());  // a corner: odd, but inside
  CHECK(problem([](CameraIntrinsics& c) { c.v0 = -0.5; }).what.find("outside the 640x480 image") != std::string::npos);
  try {
    load_camera_intrinsics(write_file("outside.yaml", replace(kGood, "321.25", "3212.5")));
    FAIL("accepted a principal point outside the image");
  } catch (const CameraFileError& e) {
    CHECK_THAT(e.what(), Catch::Matchers::Contains("camera_matrix") && Catch::Matchers::Contains("principal point (3212.5"));
  }
}

TEST_CASE("camera_file_that_makes_opencv_throw_a_standard_exception_is_a_camera_file_error", "[host][camera]") {
  // OpenCV 4.6's parser throws std::length_error, not cv::Exception, on this file: the loader still
  // gives its own error, naming the file.
  const std::string path = write_file("length_error.yaml", "%YAML:1.0\na:\n f:2\n :");
  try {
    load_camera_intrinsics(path);
    FAIL("accepted a malformed camera file");
  } catch (const CameraFileError& e) {
    CHECK_THAT(e.what(), Catch::Matchers::StartsWith(path) && Catch::Matchers::Contains("not a valid OpenCV"));
  }
}

TEST_CASE("camera_file_with_a_malformed_matrix_size_is_refused_before_opencv_allocates_it", "[host][camera]") {
  // OpenCV reads "rows:   rows: 1" as an arbitrary size and would allocate 128 GiB for it; sizes
  // beyond what the field holds are refused too.
  const std::string texts[] = {replace(kGood, "   rows: 3\n", "   rows:   rows: 1\n"),
                               replace(kGood, "   cols: 3\n", "   cols: ows: 1\n"),
                               replace(kGood, "   rows: 5\n", "   rows: 100000\n"),
                               replace(kGood, "   rows: 3\n", "   rows: -3\n")};
  for (const std::string& text : texts) {
    INFO(text);
    try {
      load_camera_intrinsics(write_file("bad_size.yaml", text));
      FAIL("accepted a matrix of a malformed size");
    } catch (const CameraFileError& e) {
      CHECK_THAT(e.what(), Catch::Matchers::Contains("opencv-matrix") || Catch::Matchers::Contains("entries"));
    }
  }
}

TEST_CASE("camera_file_whose_top_level_is_not_a_map_is_a_camera_file_error", "[host][camera]") {
  // A sequence at the top level would make OpenCV assert in operator[] (a cv::Exception).
  for (const char* text : {"%YAML:1.0\n- 1\n- 2\n", "%YAML:1.0\n-\xa5", "%YAML:1.0\n--- 42\n"}) {
    INFO(text);
    CHECK_THROWS_AS(load_camera_intrinsics(write_file("not_a_map.yaml", text)), CameraFileError);
  }
}
