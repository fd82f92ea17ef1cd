// What the host tells the controller before a run (docs/scenarios.md, "controller"; docs/protocol.md,
// SelectMode, SetGain, SetLimits, SetTarget) and when the run stops ("run"). The same sections in a
// tracker's settings file and in a simulation scenario, read by the same functions.
#pragma once

#include "vservo/host/field_reader.hpp"

namespace vservo::runner {

// Which law the moment servo runs (docs/math.md, "Which moment law"). The default is the plane
// pose: it converges from wherever the object is in view. The paper's decoupled features are what
// a settings file gets that names invariants or an interaction model, and the only choice for a
// centro-symmetric object.
enum class MomentLawChoice : int { decoupled = 0, plane_pose = 1 };

struct ServoSettings {
  double desired_depth = 0.0;  // Ẑ*, metres, what the controller is told; 0: the caller's default
  double gain_at_zero = 1.0;   // λ(0), 1/s
  double gain_at_infinity = 1.0;
  double gain_slope = 0.0;
  double max_linear_speed = 0.3;   // m/s per component (the paper's §3 peaks: 23 cm/s)
  double max_angular_speed = 1.6;  // rad/s per component, 92°/s (the paper's §3 peaks: 85°/s)
  double max_condition_number = 1000.0;
  int interaction_model = 2;  // 0 L*, 1 L, 2 their mean
  bool centro_symmetric = false;
  int first_invariant = 0;  // 0 automatic
  int second_invariant = 0;
  MomentLawChoice moment_law = MomentLawChoice::plane_pose;
  // Pose servo: v = −L⁺ (λ e + ê_t), compensating the object's own motion. Off by default (the
  // paper's law): it removes the steady lag behind a moving object (67× on a 5 cm/s conveyor), but
  // reads a static object's tracking glitches as motion for a few images (docs/math.md, "Motion
  // compensation"); a scenario or a user with a moving object turns it on.
  bool feed_forward = false;
  double convergence_threshold = 1e-4;
  int convergence_steps = 10;
  int period_ms = 20;  // one image and one control step per period (the paper's 50 Hz)
};

struct RunSettings {
  int max_iterations = 800;
  bool stop_when_converged = true;
  int extra_iterations = 0;  // iterations run on after convergence is reported
};

// The "controller" section; every field optional, range-checked, unknown ones refused.
ServoSettings read_servo_settings(FieldReader reader);
// The fields max_iterations, stop_when_converged and extra_iterations of a "run" section; the
// caller reads its own fields (a scenario's seed) and calls finish().
RunSettings read_run_settings(FieldReader& reader);

}  // namespace vservo::runner
