// The settings a host sends the controller before a scenario's run (docs/protocol.md): the servo
// mode and invariants, the gain, the limits, the target (the desired depth as the controller is
// told it, possibly wrong: paper §2.2.2) and the desired moments. One function for the SIL loop and
// for vs-tracker, so that both configure the controller with the same frames.
#pragma once

#include "vservo/common/moment_set.hpp"
#include "vservo/host/controller_link.hpp"
#include "vservo/sil/scenario.hpp"

namespace vservo::sil {

// What was sent, or the first message that could not be sent and why.
struct SettingsStatus {
  LinkStatus status;
  const char* message = "";  // the message that failed, empty when all went out
  bool ok() const { return status.ok(); }
};

SettingsStatus send_scenario_settings(ControllerLink& link, const Scenario& scenario, const MomentSet<double>& desired,
                                      int watchdog_periods = 3);

}  // namespace vservo::sil
