// vs-controller's configuration file: without one, today's controller (the simulated Viper 850 at
// its ready configuration, 20 ms); the shipped sitl.yaml says exactly that; every field read and
// checked, limits never wider than the arm's, errors naming the file, line and field.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <catch2/catch.hpp>

#include "vservo/hal/yaml_error.hpp"
#include "vservo/ports/linux/controller_settings.hpp"

using namespace vservo;
using vservo::linux_port::ArmChoice;
using vservo::linux_port::ControllerSettings;
using vservo::linux_port::default_controller_settings;
using vservo::linux_port::read_controller_settings;

namespace {

std::string write_file(const std::string& name, const std::string& text) {
  const std::filesystem::path path = std::filesystem::path(VSERVO_TEST_TMP) / name;
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path) << text;
  return path.string();
}

void check_refused(const std::string& name, const std::string& text, const std::string& where,
                   const std::string& words) {
  const std::string path = write_file(name, text);
  try {
    read_controller_settings(path);
    FAIL("accepted: " << text);
  } catch (const hal::YamlError& e) {
    INFO(e.what());
    CHECK_THAT(e.what(), Catch::StartsWith(path + ":" + where + ": ") && Catch::Contains(words));
  }
}

void check_same(const ControllerSettings& a, const ControllerSettings& b) {
  CHECK(a.arm == b.arm);
  CHECK(a.arm_parameters.name == b.arm_parameters.name);
  CHECK(a.home == b.home);
  CHECK(a.config.period_us == b.config.period_us);
  CHECK(a.config.joint_lower == b.config.joint_lower);
  CHECK(a.config.joint_upper == b.config.joint_upper);
  CHECK(a.config.max_joint_speed == b.config.max_joint_speed);
  CHECK(a.config.watchdog_periods == b.config.watchdog_periods);
  CHECK(a.config.max_counter_delta == b.config.max_counter_delta);
  CHECK(a.config.max_frames_per_step == b.config.max_frames_per_step);
  CHECK(a.config.first_measurement_grace_us == b.config.first_measurement_grace_us);
  CHECK(a.config.standstill_timeout_us == b.config.standstill_timeout_us);
  CHECK(a.config.law.gain.at_zero == b.config.law.gain.at_zero);
  CHECK(a.config.law.gain.at_infinity == b.config.law.gain.at_infinity);
  CHECK(a.config.law.gain.slope_at_zero == b.config.law.gain.slope_at_zero);
  CHECK(a.config.law.limits.max_translation == b.config.law.limits.max_translation);
  CHECK(a.config.law.limits.max_rotation == b.config.law.limits.max_rotation);
  CHECK(a.config.law.max_condition_number == b.config.law.max_condition_number);
}

}  // namespace

TEST_CASE("defaults_are_the_simulated_viper850_at_its_ready_configuration_every_20_ms") {
  const ControllerSettings s = default_controller_settings();
  const hal::ArmParameters viper = hal::viper850_parameters();
  CHECK(s.arm == ArmChoice::simulated);
  CHECK(s.arm_parameters.name == "viper850");
  CHECK(s.home == hal::viper850_ready_configuration());
  CHECK(s.config.period_us == 20000U);
  CHECK(s.config.joint_lower == viper.joint_lower.cast<float>());
  CHECK(s.config.joint_upper == viper.joint_upper.cast<float>());
  CHECK(s.config.max_joint_speed == viper.max_joint_speed.cast<float>());
  // No key by default (there is no default key): valid once one is given.
  CHECK_FALSE(s.config.has_key());
  CHECK_FALSE(s.config.valid());
  app::ControllerConfig<double> keyed = s.config;
  keyed.key[5] = 1;
  CHECK(keyed.valid());
}

TEST_CASE("shipped_sitl_file_gives_the_defaults") {
  check_same(read_controller_settings(VSERVO_SITL_YAML), default_controller_settings());
}

TEST_CASE("empty_file_gives_the_defaults") {
  check_same(read_controller_settings(write_file("empty.yaml", "%YAML:1.0\n---\n# nothing\n")),
             default_controller_settings());
}

TEST_CASE("fields_are_read_with_their_units") {
  const ControllerSettings s = read_controller_settings(write_file(
      "fields.yaml",
      "period_ms: 10\narm: bus_only\nhome_deg: [10, -80, 170, 0, 50, 0]\n"
      "joint_lower_deg: [-90, -180, -20, -180, -110, -350]\njoint_upper_deg: [90, 40, 250, 180, 110, 350]\n"
      "max_joint_speed_deg_s: [45, 45, 45, 90, 90, 90]\nwatchdog_periods: 5\nmax_counter_delta: 1\n"
      "max_frames_per_step: 32\nfirst_measurement_grace_ms: 250\nstandstill_timeout_ms: 1200\n"
      "control_law: { gain: 0.8, max_linear_speed: 0.1, max_angular_speed: 0.3 }\n"));
  constexpr double kDegree = 3.14159265358979323846 / 180.0;
  CHECK(s.arm == ArmChoice::bus_only);
  CHECK(s.config.period_us == 10000U);
  CHECK(s.home(0) == Approx(10 * kDegree));
  CHECK(s.config.joint_lower(0) == Approx(-90 * kDegree));
  CHECK(s.config.joint_upper(2) == Approx(250 * kDegree));
  CHECK(s.config.max_joint_speed(3) == Approx(90 * kDegree));
  CHECK(s.config.watchdog_periods == 5);
  CHECK(s.config.max_counter_delta == 1);
  CHECK(s.config.max_frames_per_step == 32);
  CHECK(s.config.first_measurement_grace_us == 250000U);
  CHECK(s.config.standstill_timeout_us == 1200000U);
  CHECK(s.config.law.gain.at_zero == 0.8);
  CHECK(s.config.law.gain.at_infinity == 0.8);
  CHECK(s.config.law.limits.max_translation == 0.1);
  CHECK(s.config.law.limits.max_rotation == 0.3);
  // The arm's own limits stay the arm's: the controller's are the narrower ones.
  CHECK(s.arm_parameters.joint_lower == hal::viper850_parameters().joint_lower);
}

TEST_CASE("arm_parameter_file_is_found_relative_to_the_configuration_file") {
  std::ifstream in(VSERVO_VIPER850_YAML);
  std::stringstream file;
  file << in.rdbuf();
  std::string text = file.str();
  const std::string marker = "name: viper850";
  REQUIRE(text.find(marker) != std::string::npos);
  text.replace(text.find(marker), marker.size(), "name: installed_arm");
  write_file("relative/arms/installed.yaml", text);
  const ControllerSettings s =
      read_controller_settings(write_file("relative/config.yaml", "arm_parameters: arms/installed.yaml\n"));
  CHECK(s.arm_parameters.name == "installed_arm");
  REQUIRE_THROWS_WITH(read_controller_settings(write_file("relative/missing.yaml", "arm_parameters: nothere.yaml\n")),
                      Catch::Contains("relative/nothere.yaml"));
}

TEST_CASE("limits_wider_than_the_arm_are_refused_with_field_and_line") {
  check_refused("wide_lower.yaml", "period_ms: 20\njoint_lower_deg: [-170, -190, -30, -190, -120, -360]\n",
                "2: joint_lower_deg[2]", "outside the arm's joint range");
  check_refused("wide_upper.yaml", "joint_upper_deg:\n  - 170\n  - 46\n  - 256\n  - 190\n  - 120\n  - 360\n",
                "3: joint_upper_deg[1]", "outside the arm's joint range");
  check_refused("fast.yaml", "max_joint_speed_deg_s: [90, 90, 91, 180, 180, 180]\n", "1: max_joint_speed_deg_s[2]",
                "outside the arm's speed range");
  check_refused("crossed.yaml", "joint_lower_deg: [0, 0, 0, 0, 0, 0]\njoint_upper_deg: [10, 10, 0, 10, 10, 10]\n",
                "2: joint_upper_deg[2]", "not below");
}

TEST_CASE("home_outside_the_controller_limits_is_refused") {
  check_refused("home.yaml", "home_deg: [0, -90, 180, 0, 130, 0]\n", "1: home_deg[4]",
                "outside the controller's joint limits");
  check_refused("home_default.yaml", "joint_upper_deg: [170, 45, 256, 190, 50, 360]\n", "1: home_deg",
                "the arm's own home is outside");
}

TEST_CASE("bad_values_and_unknown_fields_are_refused_with_field_and_line") {
  check_refused("period.yaml", "# a comment\nperiod_ms: 0\n", "2: period_ms", "[1, 1000]");
  check_refused("arm.yaml", "arm: real\n", "1: arm", "simulated, bus_only");
  check_refused("watchdog.yaml", "watchdog_periods: 256\n", "1: watchdog_periods", "[1, 255]");
  check_refused("delta.yaml", "max_counter_delta: 16\n", "1: max_counter_delta", "[1, 15]");
  check_refused("grace.yaml", "first_measurement_grace_ms: 0\n", "1: first_measurement_grace_ms", "[1, 10000]");
  check_refused("standstill.yaml", "standstill_timeout_ms: 10001\n", "1: standstill_timeout_ms", "[1, 10000]");
  check_refused("gain.yaml", "control_law:\n  gain: .nan\n", "2: control_law.gain", "finite");
  check_refused("typo.yaml", "period_ms: 20\nperiod: 10\n", "2: period", "unknown field");
  check_refused("law_typo.yaml", "control_law:\n  gain_at_zeroo: 1\n", "2: control_law.gain_at_zeroo", "unknown field");
}
