// vs-controller's installation: which arm it drives, that arm's parameters and start pose, and the
// controller application's own configuration (period, watchdog, E2E tolerance, bounded work, the
// control law's start values, joint limits no wider than the arm's), read from the controller's
// configuration file (--config; docs/controller.md lists every field with its unit and range).
// Without a file: the simulated Viper 850 at its ready configuration, a 20 ms period.
#pragma once

#include <string>

#include "vservo/app/controller_config.hpp"
#include "vservo/hal/arm_parameters.hpp"

namespace vservo::linux_port {

enum class ArmChoice {
  simulated,  // SITL: the simulated arm (hal/simulated_arm) moves as commanded
  bus_only,   // a real arm on the bus acts on the controller's CameraVelocity frames (hal/bus_only)
};

const char* to_string(ArmChoice arm);

struct ControllerSettings {
  ArmChoice arm = ArmChoice::simulated;
  hal::ArmParameters arm_parameters;   // the arm's geometry and its own limits
  hal::Vector6d home = hal::Vector6d::Zero();  // rad: where the simulated arm starts, where a bus-only arm is
  app::ControllerConfig<double> config;        // what the controller application is built with
};

// The settings without a configuration file.
ControllerSettings default_controller_settings();

// Reads a configuration file; absent fields keep default_controller_settings()'s values. Throws
// hal::YamlError (file, line, field), hal::ArmParameterError (the arm's parameter file) or
// hal::KeyFileError (the key file `key_file` names). Without `key_file` the configuration has no
// key: the command line gives it (--key).
ControllerSettings read_controller_settings(const std::string& path);

}  // namespace vservo::linux_port
