#include "vservo/sil/scenario_arm.hpp"

#include <cmath>
#include <filesystem>

namespace vservo::sil {

ScenarioArm scenario_arm(const Scenario& scenario) {
  ScenarioArm arm;
  if (scenario.arm.parameters == "viper850") {
    arm.parameters = hal::viper850_parameters();
  } else {
    std::filesystem::path p(scenario.arm.parameters);
    if (!p.is_absolute() && !std::filesystem::exists(p)) p = std::filesystem::path(scenario.source).parent_path() / p;
    arm.parameters = hal::read_arm_parameters(p.string());
  }
  arm.home = scenario.arm.has_home ? Eigen::Matrix<double, 6, 1>(scenario.arm.home_deg * (M_PI / 180.0))
                                   : arm.parameters.home;
  return arm;
}

app::ControllerConfig<double> scenario_controller_config(const Scenario& scenario, const hal::ArmParameters& arm) {
  app::ControllerConfig<double> c;
  c.period_us = static_cast<std::uint32_t>(scenario.controller.period_ms) * 1000U;
  c.joint_lower = arm.joint_lower.cast<float>();
  c.joint_upper = arm.joint_upper.cast<float>();
  c.max_joint_speed = arm.max_joint_speed.cast<float>();
  return c;
}

}  // namespace vservo::sil
