// The settings a host sends the controller before a run (docs/protocol.md): the servo mode and
// invariants, the gain, the limits, the target (the desired depth as the controller is told it,
// possibly wrong: paper §2.2.2) and the reference — the desired moments, or the desired pose c*Mo of
// the 2½D servo. One function for every host (the one-process simulation, vs-tracker, vs-sim over
// CAN), so that all configure the controller with the same frames.
#pragma once

#include "vservo/host/controller_link.hpp"
#include "vservo/measurement/observation.hpp"
#include "vservo/runner/servo_settings.hpp"

namespace vservo::runner {

// What was sent, or the first message that could not be sent and why.
struct SettingsStatus {
  LinkStatus status;
  const char* message = "";  // the message that failed, empty when all went out
  bool ok() const { return status.ok(); }
};

// `desired`: the observation taught at the desired pose (its kind selects the servo mode: moments
// or pose); `desired_depth`: Ẑ* as the controller is to be told it.
SettingsStatus send_servo_settings(ControllerLink& link, const ServoSettings& settings, double desired_depth,
                                   const measurement::Observation& desired, int watchdog_periods = 3);

}  // namespace vservo::runner
