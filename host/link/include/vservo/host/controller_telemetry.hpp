// What the controller last told the host (docs/protocol.md, controller → host messages), decoded
// to engineering units, with how many samples of each arrived.
#pragma once

#include <cstdint>

#include <Eigen/Core>

#include "vservo/protocol/wire_enums.hpp"

namespace vservo {

struct ControllerTelemetry {
  // ControllerHeartbeat
  protocol::SupervisorState state = protocol::SupervisorState::idle;
  protocol::ServoMode mode = protocol::ServoMode::none;
  protocol::FaultCode fault = protocol::FaultCode::none;
  int step_count = 0;       // modulo 65536
  double error_norm = 0.0;  // ‖s − s*‖ of the last step, 1e-4 resolution
  // CameraVelocity: (v, ω) of the camera, camera frame, m/s and rad/s
  Eigen::Matrix<double, 6, 1> camera_velocity = Eigen::Matrix<double, 6, 1>::Zero();
  // JointPosition (or an arm node's ArmJointPosition), JointVelocity: rad, rad/s
  Eigen::Matrix<double, 6, 1> joint_position = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::Matrix<double, 6, 1> joint_velocity = Eigen::Matrix<double, 6, 1>::Zero();
  // FaultCounters, as the controller counts them
  double crc_errors = 0;
  double counter_repeats = 0;
  double counter_jumps = 0;
  double partial_samples = 0;
  double range_errors = 0;
  double stale_measurements = 0;
  double bus_errors = 0;
  double authentication_failures = 0;
  double sessions_started = 0;
  double standstill_violations = 0;

  int heartbeats = 0;
  int velocities = 0;
  int joint_positions = 0;
  int joint_velocities = 0;
  int counter_reports = 0;
};

}  // namespace vservo
