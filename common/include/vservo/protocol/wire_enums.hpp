// The enumerations the protocol carries, shared by both ends of the bus. Values are wire codes:
// never renumber, only append (docs/protocol.md lists them, and so does the DBC's VAL_ table).
#pragma once

#include <cstdint>

namespace vservo::protocol {

// ControllerCommand.CommandCode
enum class CommandCode : std::uint8_t {
  none = 0,
  enable = 1,       // idle → servoing, if a reference is set and measurements are fresh
  disable = 2,      // → idle, zero velocity
  stop = 3,         // emergency stop: → fault (latched), arm stopped
  clear_fault = 4,  // fault → idle
};
inline constexpr int kMaxCommandCode = 4;

// ControllerHeartbeat.SupervisorState
enum class SupervisorState : std::uint8_t { idle = 0, servoing = 1, converged = 2, fault = 3 };
inline constexpr int kMaxSupervisorState = 3;

// SelectMode.ServoMode, ControllerHeartbeat.ServoMode
enum class ServoMode : std::uint8_t {
  none = 0,
  moments = 1,  // paper §2: decoupled moment features from MomentSample
  pose = 2,     // paper §3: 2½D servo from ObjectPose
};
inline constexpr int kMaxServoMode = 2;

// ControllerHeartbeat.FaultCode: why the supervisor latched a fault (the first cause is kept).
enum class FaultCode : std::uint8_t {
  none = 0,
  stale_measurement = 1,    // watchdog: no valid measurement for the configured time
  invalid_measurement = 2,  // features could not be computed (empty region, NaN, ...)
  ill_conditioned = 3,      // the control law refused the interaction matrix
  joint_limit = 4,          // a joint is outside its limits or moves faster than allowed
  arm_fault = 5,            // the arm refused a command or reported a fault
  bus_off = 6,              // the CAN controller went bus-off, or took no frame for W steps
  emergency_stop = 7,       // ControllerCommand stop
  not_configured = 8,       // enable without a reference (desired features or pose)
  tracking_lost = 9,        // the tracker reported that it lost the object
  law_not_offered = 10,     // enable with a moment law this controller does not compute (the
                            // fixed-point one has the decoupled law only)
};
inline constexpr int kMaxFaultCode = 10;

// TrackingStatus.TrackingState
enum class TrackingState : std::uint8_t { initialising = 0, tracking = 1, lost = 2 };
inline constexpr int kMaxTrackingState = 2;

// MomentSample.MomentKind
inline constexpr int kMomentKindDense = 0;
inline constexpr int kMomentKindDiscrete = 1;

constexpr const char* to_string(CommandCode code) {
  switch (code) {
    case CommandCode::none: return "none";
    case CommandCode::enable: return "enable";
    case CommandCode::disable: return "disable";
    case CommandCode::stop: return "stop";
    case CommandCode::clear_fault: return "clear fault";
  }
  return "unknown";
}

constexpr const char* to_string(ServoMode mode) {
  switch (mode) {
    case ServoMode::none: return "none";
    case ServoMode::moments: return "moments";
    case ServoMode::pose: return "pose";
  }
  return "unknown";
}

constexpr const char* to_string(TrackingState state) {
  switch (state) {
    case TrackingState::initialising: return "initialising";
    case TrackingState::tracking: return "tracking";
    case TrackingState::lost: return "lost";
  }
  return "unknown";
}

constexpr const char* to_string(SupervisorState state) {
  switch (state) {
    case SupervisorState::idle: return "idle";
    case SupervisorState::servoing: return "servoing";
    case SupervisorState::converged: return "converged";
    case SupervisorState::fault: return "fault";
  }
  return "unknown";
}

constexpr const char* to_string(FaultCode fault) {
  switch (fault) {
    case FaultCode::none: return "none";
    case FaultCode::stale_measurement: return "stale measurement";
    case FaultCode::invalid_measurement: return "invalid measurement";
    case FaultCode::ill_conditioned: return "interaction matrix refused";
    case FaultCode::joint_limit: return "joint limit";
    case FaultCode::arm_fault: return "arm fault";
    case FaultCode::bus_off: return "CAN bus-off";
    case FaultCode::emergency_stop: return "emergency stop";
    case FaultCode::not_configured: return "no reference set";
    case FaultCode::tracking_lost: return "tracking lost";
    case FaultCode::law_not_offered: return "moment law not offered";
  }
  return "unknown";
}

}  // namespace vservo::protocol
