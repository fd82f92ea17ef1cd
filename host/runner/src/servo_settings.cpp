#include "vservo/runner/servo_settings.hpp"

#include <string>
#include <vector>

namespace vservo::runner {

ServoSettings read_servo_settings(FieldReader r) {
  ServoSettings c;
  c.desired_depth = r.number("desired_depth", 0.0, 0.0, 100.0);
  c.gain_at_zero = r.number("gain", c.gain_at_zero, 1e-3, 60.0);
  c.gain_at_infinity = c.gain_at_zero;
  c.gain_at_zero = r.number("gain_at_zero", c.gain_at_zero, 1e-3, 60.0);
  c.gain_at_infinity = r.number("gain_at_infinity", c.gain_at_infinity, 1e-3, 60.0);
  c.gain_slope = r.number("gain_slope", 0.0, 0.0, 600.0);
  c.max_linear_speed = r.number("max_linear_speed", c.max_linear_speed, 1e-3, 6.0);
  c.max_angular_speed = r.number("max_angular_speed", c.max_angular_speed, 1e-3, 6.0);
  c.max_condition_number = r.number("max_condition_number", c.max_condition_number, 1.0, 65000.0);
  c.interaction_model = r.choice("interaction", c.interaction_model, {"desired", "current", "mean"});
  c.centro_symmetric = r.boolean("centro_symmetric", false);
  const std::vector<std::string> invariants = {"auto", "c1", "c2", "c3", "c4", "c5",  "c6", "c7",
                                               "c8",   "c9", "c10", "sx", "sy", "px", "py"};
  c.first_invariant = r.choice("first_invariant", 0, invariants);
  c.second_invariant = r.choice("second_invariant", 0, invariants);
  if ((c.first_invariant == 0) != (c.second_invariant == 0)) {
    r.fail("second_invariant", "give both invariants or neither (auto)");
  }
  // centro_symmetric belongs to both laws (the plane-pose law then takes the nearer of the two poses
  // a half-turn apart); an interaction model or invariants only to the decoupled one.
  const bool paper_features_named = r.has("interaction") || c.first_invariant != 0;
  const MomentLawChoice implied = paper_features_named ? MomentLawChoice::decoupled : MomentLawChoice::plane_pose;
  c.moment_law = static_cast<MomentLawChoice>(r.choice("moment_law", static_cast<int>(implied), {"decoupled", "plane_pose"}));
  if (c.moment_law == MomentLawChoice::plane_pose && paper_features_named) {
    r.fail("moment_law", "plane_pose takes no interaction or invariants: those are the decoupled law's");
  }
  c.feed_forward = r.boolean("feed_forward", c.feed_forward);
  c.convergence_threshold = r.number("convergence_threshold", c.convergence_threshold, 0.0, 0.6);
  c.convergence_steps = r.integer("convergence_steps", c.convergence_steps, 1, 255);
  c.period_ms = r.integer("period_ms", c.period_ms, 1, 1000);
  r.finish();
  return c;
}

RunSettings read_run_settings(FieldReader& r) {
  RunSettings run;
  run.max_iterations = r.integer("max_iterations", run.max_iterations, 1, 1000000);
  run.stop_when_converged = r.boolean("stop_when_converged", run.stop_when_converged);
  run.extra_iterations = r.integer("extra_iterations", 0, 0, 1000000);
  return run;
}

}  // namespace vservo::runner
