#include "vservo/runner/servo_settings_sender.hpp"

#include <algorithm>
#include <iterator>

namespace vservo::runner {

SettingsStatus send_servo_settings(ControllerLink& link, const ServoSettings& settings, double desired_depth,
                                   const measurement::Observation& desired, int watchdog_periods) {
  const ServoSettings& c = settings;
  const bool pose = desired.kind == measurement::ObservationKind::pose;
  MomentServoSelection selection;
  selection.mode = pose ? protocol::ServoMode::pose : protocol::ServoMode::moments;
  selection.centro_symmetric = c.centro_symmetric;
  selection.interaction_model = c.interaction_model;
  selection.first_invariant = c.first_invariant;
  selection.second_invariant = c.second_invariant;
  selection.feed_forward = pose && c.feed_forward;  // the moment servo has none: never asked of it
  selection.plane_pose_law = !pose && c.moment_law == MomentLawChoice::plane_pose;
  TargetSettings target;
  target.desired_depth = desired_depth;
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
      pose ? Sent{"DesiredPose", link.desired_pose(desired.cMo)}
           : Sent{"DesiredMoments", link.desired_moments(desired.moments)},
  };
  const Sent* failed = std::find_if(std::begin(sent), std::end(sent), [](const Sent& s) { return !s.status.ok(); });
  if (failed == std::end(sent)) return {};
  return {failed->status, failed->message};
}

}  // namespace vservo::runner
