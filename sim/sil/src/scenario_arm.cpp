#include "vservo/sil/scenario_arm.hpp"

#include <cmath>

#include "vservo/host/file_next_to.hpp"

namespace vservo::sil {

ScenarioArm scenario_arm(const Scenario& scenario) {
  ScenarioArm arm;
  if (scenario.arm.parameters == "viper850") {
    arm.parameters = hal::viper850_parameters();
  } else {
    arm.parameters = hal::read_arm_parameters(file_next_to(scenario.arm.parameters, scenario.source));
  }
  arm.home = scenario.arm.has_home ? Eigen::Matrix<double, 6, 1>(scenario.arm.home_deg * (M_PI / 180.0))
                                   : arm.parameters.home;
  return arm;
}

app::ControllerConfig<double> scenario_controller_config(const Scenario& scenario, const hal::ArmParameters& arm) {
  app::ControllerConfig<double> c;
  c.period_us = static_cast<std::uint32_t>(scenario.controller.period_ms) * 1000U;
  c.joint_position_period_us = 0;  // lockstep: the simulated camera renders at every step's joints
  c.joint_lower = arm.joint_lower.cast<float>();
  c.joint_upper = arm.joint_upper.cast<float>();
  c.max_joint_speed = arm.max_joint_speed.cast<float>();
  return c;
}

}  // namespace vservo::sil
