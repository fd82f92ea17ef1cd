// The arm's parameter file: the shipped default equals viper850_parameters(), files round-trip, and
// every kind of bad file throws an ArmParameterError naming the file and the field.
#include <fstream>
#include <sstream>
#include <string>

#include <catch2/catch.hpp>

#include "vservo/hal/arm_parameters.hpp"

using namespace vservo;
using namespace vservo::hal;

namespace {

std::string shipped_text() {
  std::ifstream in(VSERVO_VIPER850_YAML);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string write_file(const std::string& name, const std::string& text) {
  const std::string path = std::string(VSERVO_TEST_TMP) + "/" + name;
  std::ofstream(path) << text;
  return path;
}

// The shipped file with the line starting with `key:` replaced (or removed when `line` is empty).
std::string with_line(const std::string& key, const std::string& line) {
  std::istringstream in(shipped_text());
  std::string out, current;
  bool found = false;
  while (std::getline(in, current)) {
    if (current.rfind(key + ":", 0) == 0) {
      found = true;
      if (!line.empty()) out += line + "\n";
    } else {
      out += current + "\n";
    }
  }
  REQUIRE(found);
  return out;
}

// Both parameter sets equal: strings and limits exactly, the rest to 1e-12 (degrees ↔ radians and
// the decimal text of OpenCV's writer cost a few ulps).
void check_equal(const ArmParameters& a, const ArmParameters& b) {
  CHECK(a.name == b.name);
  for (std::size_t i = 0; i < 6; ++i) {
    CHECK(a.joints[i].a == Approx(b.joints[i].a).margin(1e-12));
    CHECK(a.joints[i].alpha == Approx(b.joints[i].alpha).margin(1e-12));
    CHECK(a.joints[i].d == Approx(b.joints[i].d).margin(1e-12));
    CHECK(a.joints[i].theta_offset == Approx(b.joints[i].theta_offset).margin(1e-12));
  }
  CHECK((a.joint_lower - b.joint_lower).norm() < 1e-12);
  CHECK((a.joint_upper - b.joint_upper).norm() < 1e-12);
  CHECK((a.max_joint_speed - b.max_joint_speed).norm() < 1e-12);
  CHECK((a.home - b.home).norm() < 1e-12);
  CHECK((a.flange_M_camera.matrix() - b.flange_M_camera.matrix()).norm() < 1e-12);
  CHECK(a.max_translation_speed == Approx(b.max_translation_speed).margin(1e-12));
  CHECK(a.max_rotation_speed == Approx(b.max_rotation_speed).margin(1e-12));
  CHECK(a.singular_value_threshold == b.singular_value_threshold);
  CHECK(a.max_damping == b.max_damping);
  CHECK(a.singular_tolerance == b.singular_tolerance);
  CHECK(a.limit_lookahead == b.limit_lookahead);
  CHECK(a.max_integration_step == b.max_integration_step);
}

void check_rejected(const std::string& name, const std::string& text, const std::string& field) {
  const std::string path = write_file(name, text);
  REQUIRE_THROWS_AS(read_arm_parameters(path), ArmParameterError);
  REQUIRE_THROWS_WITH(read_arm_parameters(path), Catch::Contains(path) && Catch::Contains("'" + field + "'"));
}

}  // namespace

TEST_CASE("shipped_viper850_file_equals_the_built_in_default") {
  const ArmParameters p = viper850_parameters();
  REQUIRE_NOTHROW(validate(p));
  check_equal(read_arm_parameters(VSERVO_VIPER850_YAML), p);
}

TEST_CASE("written_parameters_read_back_equal") {
  // Hand-eye rotations of every kind, the gimbal lock of the Rx Ry Rz angles (ry = ±90°) included.
  const double half_pi = 1.57079632679489661923;
  const Eigen::Matrix3d rotations[] = {
      viper850_parameters().flange_M_camera.linear(),
      Eigen::AngleAxisd(-2.9, Eigen::Vector3d(1, 2, -3).normalized()).toRotationMatrix(),
      (Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()) * Eigen::AngleAxisd(half_pi, Eigen::Vector3d::UnitY()) *
       Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitZ()))
          .toRotationMatrix(),
      Eigen::AngleAxisd(-half_pi, Eigen::Vector3d::UnitY()).toRotationMatrix()};
  for (const Eigen::Matrix3d& rotation : rotations) {
    ArmParameters p = viper850_parameters();
    p.name = "modified";
    p.joints[2].theta_offset = 0.123456789012345;
    p.flange_M_camera.linear() = rotation;
    p.flange_M_camera.translation() << 0.01, -0.02, 0.1;
    p.limit_lookahead = 0.0;
    const std::string path = std::string(VSERVO_TEST_TMP) + "/round_trip.yaml";
    write_arm_parameters(p, path);
    check_equal(read_arm_parameters(path), p);
  }
}

TEST_CASE("missing_field_is_named") {
  check_rejected("missing.yaml", with_line("max_damping", ""), "max_damping");
  check_rejected("missing_camera.yaml", with_line("camera_translation", ""), "camera_translation");
  check_rejected("missing_name.yaml", with_line("name", ""), "name");
}

TEST_CASE("wrong_size_is_named") {
  check_rejected("short_lower.yaml", with_line("joint_lower_deg", "joint_lower_deg: [ -170, -190, -29, -190, -120 ]"),
                 "joint_lower_deg");
  check_rejected("long_camera.yaml", with_line("camera_translation", "camera_translation: [ 0, 0, 0, 1 ]"),
                 "camera_translation");
  // Five joints: drop the last row.
  std::string text = shipped_text();
  const std::string last_row = "  - { a: 0.0, alpha_deg: 0.0, d: 0.080, theta_offset_deg: -180.0 }\n";
  REQUIRE(text.find(last_row) != std::string::npos);
  text.erase(text.find(last_row), last_row.size());
  check_rejected("five_joints.yaml", text, "joints");
}

TEST_CASE("non_finite_and_non_numeric_values_are_named") {
  check_rejected("inf_speed.yaml", with_line("max_translation_speed", "max_translation_speed: .inf"),
                 "max_translation_speed");
  check_rejected("nan_home.yaml", with_line("home_deg", "home_deg: [ 0, -90, .nan, 0, 60, 0 ]"), "home_deg[2]");
  check_rejected("text_step.yaml", with_line("max_integration_step", "max_integration_step: fast"),
                 "max_integration_step");
  std::string text = shipped_text();
  const std::string row = "{ a: 0.365, alpha_deg: 0.0,";
  REQUIRE(text.find(row) != std::string::npos);
  text.replace(text.find(row), row.size(), "{ a: 0.365, alpha_deg: .nan,");
  check_rejected("nan_alpha.yaml", text, "joints[1].alpha_deg");
}

TEST_CASE("lower_limit_not_below_upper_is_named") {
  check_rejected("crossed.yaml",
                 with_line("joint_lower_deg", "joint_lower_deg: [ -170.0, -190.0, 256.0, -190.0, -120.0, -360.0 ]"),
                 "joint_lower_deg[2]");
}

TEST_CASE("out_of_domain_values_are_named") {
  check_rejected("zero_speed.yaml",
                 with_line("max_joint_speed_deg_s", "max_joint_speed_deg_s: [ 90, 90, 90, 0, 180, 180 ]"),
                 "max_joint_speed_deg_s[3]");
  check_rejected("home_outside.yaml", with_line("home_deg", "home_deg: [ 0, -90, 180, 0, 130, 0 ]"), "home_deg[4]");
  check_rejected("negative_damping.yaml", with_line("max_damping", "max_damping: -0.1"), "max_damping");
  check_rejected("tolerance_one.yaml", with_line("singular_tolerance", "singular_tolerance: 1.0"),
                 "singular_tolerance");
}

TEST_CASE("unreadable_file_names_the_path") {
  REQUIRE_THROWS_WITH(read_arm_parameters("/nonexistent/arm.yaml"), Catch::Contains("/nonexistent/arm.yaml"));
  const std::string path = write_file("not_a_map.yaml", "%YAML:1.0\n---\n- 1\n- 2\n");
  REQUIRE_THROWS_WITH(read_arm_parameters(path), Catch::Contains(path));
}
