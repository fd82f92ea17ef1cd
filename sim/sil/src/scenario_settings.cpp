#include "vservo/sil/scenario_settings.hpp"

#include <algorithm>
#include <iterator>

namespace vservo::sil {

SettingsStatus send_scenario_settings(ControllerLink& link, const Scenario& scenario, const MomentSet<double>& desired,
                                      int watchdog_periods) {
  const ControllerSpec& c = scenario.controller;
  MomentServoSelection selection;
  selection.centro_symmetric = c.centro_symmetric;
  selection.interaction_model = c.interaction_model;
  selection.first_invariant = c.first_invariant;
  selection.second_invariant = c.second_invariant;
  TargetSettings target;
  target.desired_depth = scenario.told_desired_depth();
  target.convergence_threshold = c.convergence_threshold;
  target.convergence_steps = c.convergence_steps;
  target.watchdog_periods = watchdog_periods;
  struct Sent {
    const char* message = "";
    LinkStatus status;
  };
  const Sent sent[] = {
      {"SelectMode", link.select(selection)},
      {"SetGain", link.set_gain(c.gain_at_zero, c.gain_at_infinity, c.gain_slope)},
      {"SetLimits", link.set_limits(c.max_linear_speed, c.max_angular_speed, c.max_condition_number)},
      {"SetTarget", link.set_target(target)},
      {"DesiredMoments", link.desired_moments(desired)},
  };
  const Sent* failed = std::find_if(std::begin(sent), std::end(sent), [](const Sent& s) { return !s.status.ok(); });
  if (failed == std::end(sent)) return {};
  return {failed->status, failed->message};
}

}  // namespace vservo::sil
