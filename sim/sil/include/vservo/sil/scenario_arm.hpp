// What a scenario says about the arm and the controller, resolved once for every process that runs
// it: the one-process SIL loop and vs-sim over CAN (which renders from the joint telemetry).
#pragma once

#include <Eigen/Core>

#include "vservo/app/controller_config.hpp"
#include "vservo/sil/scenario.hpp"
#include "vservo/hal/arm_parameters.hpp"

namespace vservo::sil {

struct ScenarioArm {
  hal::ArmParameters parameters;
  Eigen::Matrix<double, 6, 1> home;  // rad: the scenario's arm.home_deg, else the parameters' home
};

// Reads arm.parameters ("viper850" or a YAML file, relative to the scenario's folder when it is not
// found as given); throws hal::ArmParameterError naming the file and field, and ScenarioError when
// the controller's period is not shorter than the arm's command timeout.
ScenarioArm scenario_arm(const Scenario& scenario);

// The controller's own configuration for the scenario: its period and the arm's joint limits.
// Everything else the host sends over the bus (runner::send_servo_settings).
app::ControllerConfig<double> scenario_controller_config(const Scenario& scenario, const hal::ArmParameters& arm);

}  // namespace vservo::sil
