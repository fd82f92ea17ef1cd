#include "vservo/sil/scenario_arm.hpp"

#include <cmath>
#include <string>

#include "vservo/host/file_next_to.hpp"
#include "vservo/sil/scenario_file.hpp"

namespace vservo::sil {

ScenarioArm scenario_arm(const Scenario& scenario) {
  ScenarioArm arm;
  if (scenario.arm.parameters == "viper850") {
    arm.parameters = hal::viper850_parameters();
  } else {
    arm.parameters = hal::read_arm_parameters(file_next_to(scenario.arm.parameters, scenario.source));
  }
  // The arm stops by its own watchdog once no command came for command_timeout: with a period as
  // long it would stop between every two commands and the run would never converge.
  const double period_s = scenario.controller.period_ms * 1e-3;
  if (period_s >= arm.parameters.command_timeout) {
    throw ScenarioError(scenario.source + ": controller.period_ms: " + std::to_string(scenario.controller.period_ms) +
                        " ms is not shorter than the arm's command_timeout (" +
                        std::to_string(arm.parameters.command_timeout) +
                        " s): the arm would stop by its own watchdog between two commands");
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
