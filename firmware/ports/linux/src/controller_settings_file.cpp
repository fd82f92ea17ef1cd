#include <array>
#include <cmath>
#include <filesystem>
#include <string>

#include "vservo/hal/yaml_document.hpp"
#include "vservo/hal/key_file.hpp"
#include "vservo/hal/yaml_field_reader.hpp"
#include "vservo/ports/linux/controller_settings.hpp"
#include "vservo/protocol/e2e_protection.hpp"

namespace vservo::linux_port {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegree = kPi / 180.0;
// The frame counter is 4 bits (protocol::kCounterModulus): a step of 16 is a repeat.
constexpr long kMaxCounterDelta = protocol::kCounterModulus - 1;

std::string degrees_text(double radians) {
  std::string s = std::to_string(radians / kDegree);
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s;
}

// A vector of 6 angles in degrees (or degrees/s), each within [low(i), high(i)] (radians); `fallback`
// when absent.
hal::Vector6d joint_vector(hal::YamlFieldReader& r, const std::string& key, const hal::Vector6d& fallback,
                           const hal::Vector6d& low, const hal::Vector6d& high, const char* what) {
  if (!r.has(key)) return fallback;
  const std::array<double, 6> values = r.numbers<6>(key, {}, -1e4, 1e4);
  hal::Vector6d v;
  for (int i = 0; i < 6; ++i) {
    v(i) = values[static_cast<std::size_t>(i)] * kDegree;
    if (v(i) < low(i) || v(i) > high(i)) {
      r.fail(key, static_cast<std::size_t>(i),
             degrees_text(v(i)) + " is outside " + what + " [" + degrees_text(low(i)) + ", " + degrees_text(high(i)) + "]");
    }
  }
  return v;
}

hal::ArmParameters arm_parameters_of(hal::YamlFieldReader& r, const std::string& config_path) {
  const std::string name = r.text("arm_parameters", "viper850");
  if (name == "viper850") return hal::viper850_parameters();
  std::filesystem::path file(name);
  if (file.is_relative()) file = std::filesystem::path(config_path).parent_path() / file;
  return hal::read_arm_parameters(file.string());
}

// What the installation allows whatever the bus asks (docs/safety.md): the control law's start
// values must be inside, and SetGain/SetLimits beyond are refused.
void read_installation(hal::YamlFieldReader r, app::ControllerConfig<double>& c) {
  app::InstallationLimits<double>& limits = c.installation;
  limits.max_gain = r.number("max_gain", limits.max_gain, 1e-3, 60.0);
  limits.max_linear_speed = r.number("max_linear_speed", limits.max_linear_speed, 1e-3, 6.0);
  limits.max_angular_speed = r.number("max_angular_speed", limits.max_angular_speed, 1e-3, 6.0);
  r.finish();
}

void check_law_within_installation(const hal::YamlFieldReader& r, const app::ControllerConfig<double>& c) {
  if (!c.installation.allow(c.law.gain)) {
    r.fail("control_law", "its gain is above installation.max_gain (" + std::to_string(c.installation.max_gain) + ")");
  }
  if (!c.installation.allow(c.law.limits)) {
    r.fail("control_law", "its speed limits are above the installation's max_linear_speed or max_angular_speed");
  }
}

protocol::AesKey key_of(hal::YamlFieldReader& r, const std::string& config_path) {
  std::filesystem::path file(r.text("key_file", ""));
  if (file.empty()) return {};
  if (file.is_relative()) file = std::filesystem::path(config_path).parent_path() / file;
  return hal::read_key_file(file.string());
}

void read_control_law(hal::YamlFieldReader law, app::ControllerConfig<double>& c) {
  AdaptiveGain<double>& gain = c.law.gain;
  if (law.has("gain")) gain = AdaptiveGain<double>::constant(law.number("gain", gain.at_zero, 1e-3, 60.0));
  gain.at_zero = law.number("gain_at_zero", gain.at_zero, 1e-3, 60.0);
  gain.at_infinity = law.number("gain_at_infinity", gain.at_infinity, 1e-3, 60.0);
  gain.slope_at_zero = law.number("gain_slope", gain.slope_at_zero, 0.0, 600.0);
  c.law.limits.max_translation = law.number("max_linear_speed", c.law.limits.max_translation, 1e-3, 6.0);
  c.law.limits.max_rotation = law.number("max_angular_speed", c.law.limits.max_rotation, 1e-3, 6.0);
  c.law.max_condition_number = law.number("max_condition_number", c.law.max_condition_number, 1.0, 65000.0);
  law.finish();
}

}  // namespace

const char* to_string(ArmChoice arm) {
  switch (arm) {
    case ArmChoice::simulated: return "simulated";
    case ArmChoice::bus_only: return "bus_only";
  }
  return "unknown";
}

ControllerSettings default_controller_settings() {
  ControllerSettings s;
  s.arm_parameters = hal::viper850_parameters();
  s.home = s.arm_parameters.home;
  s.config.period_us = 20000U;
  s.config.joint_lower = s.arm_parameters.joint_lower.cast<float>();
  s.config.joint_upper = s.arm_parameters.joint_upper.cast<float>();
  s.config.max_joint_speed = s.arm_parameters.max_joint_speed.cast<float>();
  return s;
}

ControllerSettings read_controller_settings(const std::string& path) {
  const hal::YamlNode root = hal::read_yaml_file(path);
  if (root.is_null()) return default_controller_settings();
  hal::YamlFieldReader r(&root, "", path);
  ControllerSettings s = default_controller_settings();
  app::ControllerConfig<double>& c = s.config;

  c.period_us = static_cast<std::uint32_t>(r.integer("period_ms", 20, 1, 1000)) * 1000U;
  s.arm = r.choice("arm", 0, {"simulated", "bus_only"}) == 0 ? ArmChoice::simulated : ArmChoice::bus_only;
  s.arm_parameters = arm_parameters_of(r, path);
  const hal::ArmParameters& arm = s.arm_parameters;

  // The controller's limits may be narrower than the arm's, never wider.
  const hal::Vector6d lower = joint_vector(r, "joint_lower_deg", arm.joint_lower, arm.joint_lower, arm.joint_upper,
                                           "the arm's joint range");
  const hal::Vector6d upper = joint_vector(r, "joint_upper_deg", arm.joint_upper, arm.joint_lower, arm.joint_upper,
                                           "the arm's joint range");
  for (int i = 0; i < 6; ++i) {
    if (!(lower(i) < upper(i))) {
      r.fail(r.has("joint_upper_deg") ? "joint_upper_deg" : "joint_lower_deg", static_cast<std::size_t>(i),
             "the lower limit " + degrees_text(lower(i)) + " is not below the upper " + degrees_text(upper(i)));
    }
  }
  const hal::Vector6d speed = joint_vector(r, "max_joint_speed_deg_s", arm.max_joint_speed,
                                           hal::Vector6d::Constant(1e-3 * kDegree), arm.max_joint_speed,
                                           "the arm's speed range");
  s.home = joint_vector(r, "home_deg", arm.home, lower, upper, "the controller's joint limits");
  if (!r.has("home_deg") && ((arm.home.array() < lower.array()).any() || (arm.home.array() > upper.array()).any())) {
    r.fail("home_deg", "missing: the arm's own home is outside the controller's joint limits");
  }
  c.joint_lower = lower.cast<float>();
  c.joint_upper = upper.cast<float>();
  c.max_joint_speed = speed.cast<float>();

  c.watchdog_periods = static_cast<std::uint8_t>(r.integer("watchdog_periods", c.watchdog_periods, 1, 255));
  c.max_counter_delta =
      static_cast<std::uint8_t>(r.integer("max_counter_delta", c.max_counter_delta, 1, kMaxCounterDelta));
  c.max_frames_per_step = static_cast<std::uint16_t>(r.integer("max_frames_per_step", c.max_frames_per_step, 1, 1024));
  c.first_measurement_grace_us = 1000U * static_cast<std::uint32_t>(r.integer(
                                             "first_measurement_grace_ms", c.first_measurement_grace_us / 1000U, 1, 10000));
  c.standstill_timeout_us =
      1000U * static_cast<std::uint32_t>(r.integer("standstill_timeout_ms", c.standstill_timeout_us / 1000U, 1, 10000));
  read_installation(r.child("installation"), c);
  read_control_law(r.child("control_law"), c);
  check_law_within_installation(r, c);
  c.key = key_of(r, path);
  r.finish();
  // Every field was range-checked above; what remains is a programming error. The key may still
  // come from the command line (--key).
  app::ControllerConfig<double> checked = c;
  if (!checked.has_key()) checked.key[0] = 1;
  if (!checked.valid()) throw hal::YamlError(path, 0, "", "the resulting controller configuration is not valid");
  return s;
}

}  // namespace vservo::linux_port
