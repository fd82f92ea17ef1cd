// A 6R arm as the simulation knows it: Denavit–Hartenberg geometry, joint position and speed limits,
// the hand-eye transform of the camera on the flange, the Cartesian speed limits and the constants
// of the singularity handling; the Viper 850-like default and its YAML file (docs/simulation.md,
// "Arm", lists every field).
#pragma once

#include <array>
#include <stdexcept>
#include <string>

#include <Eigen/Core>

#include "vservo/common/se3.hpp"

namespace vservo::hal {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

// Standard (distal) Denavit–Hartenberg parameters of one revolute joint: the transform from frame
// i−1 to frame i is Rz(q_i + theta_offset) · Tz(d) · Tx(a) · Rx(alpha); joint i turns about z_{i−1}.
struct DhJoint {
  double a = 0.0;             // m, along x_i
  double alpha = 0.0;         // rad, about x_i
  double d = 0.0;             // m, along z_{i−1}
  double theta_offset = 0.0;  // rad, added to the joint position q_i
};

struct ArmParameters {
  std::string name;
  std::array<DhJoint, 6> joints{};
  Vector6d joint_lower = Vector6d::Zero();      // rad
  Vector6d joint_upper = Vector6d::Zero();      // rad
  Vector6d max_joint_speed = Vector6d::Zero();  // rad/s, per joint
  Vector6d home = Vector6d::Zero();             // rad, a well-conditioned ready configuration
  Pose<double> flange_M_camera = Pose<double>::Identity();
  double max_translation_speed = 0.2;  // m/s, bound on |v| of a camera twist
  double max_rotation_speed = 0.7;     // rad/s, bound on |ω| of a camera twist
  // Damped least squares (Chiaverini 1997): a singular value σ of the camera Jacobian below the
  // threshold ε gets the damping λ² = λmax² (1 − (σ/ε)²).
  double singular_value_threshold = 0.04;
  double max_damping = 0.04;
  // A camera twist is reported singular when the damped solution misses it by more than this
  // fraction of its norm.
  double singular_tolerance = 0.05;
  // A command is refused when holding it for this long would take a joint past its limit.
  double limit_lookahead = 0.02;  // s
  // advance() integrates in sub-steps no longer than this.
  double max_integration_step = 0.001;  // s
  // The arm's own command watchdog: moving, with no command for this long, it stops by itself and
  // refuses motion until enabled again (the controller may have died). Longer than any control
  // period it is driven at (the linux port checks), short enough to stop within a few.
  double command_timeout = 0.25;  // s
};

// A parameter file or parameter set that cannot be used; what() names the file and the field.
class ArmParameterError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The Viper 850-like arm of ViSP (vpViper, vpSimulatorViper850) with its Marlin camera's hand-eye
// transform; the same values as hal/simulated_arm/viper850.yaml.
ArmParameters viper850_parameters();

// ViSP's rest position of the simulated Viper 850 with the wrist bent by 60° instead of 90°, the
// camera looking down and forward; as viper850_parameters().home.
Vector6d viper850_ready_configuration();

// Throws ArmParameterError naming the field when a value is non-finite or out of its domain.
void validate(const ArmParameters& parameters);

// Reads every field from a YAML file (the YAML subset of vservo/hal/yaml_document.hpp; angles in
// degrees); every field is required, an unknown one refused; errors name the file, line and field.
ArmParameters read_arm_parameters(const std::string& path);

// Writes the fields read_arm_parameters reads (angles in degrees, each number the shortest text that
// reads back as the same double).
void write_arm_parameters(const ArmParameters& parameters, const std::string& path);

}  // namespace vservo::hal
