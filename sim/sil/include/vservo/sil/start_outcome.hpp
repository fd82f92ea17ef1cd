// How one closed-loop run from a start ended, judged from the simulated arm's true pose rather than
// the controller's word, and why it failed: the basin benchmark's verdict per start
// (docs/benchmarks.md, "Basin of convergence").
#pragma once

#include <string>

#include "vservo/sil/scenario.hpp"

namespace vservo::sil {

// Success: the run ends without a fault with the camera this close to the desired pose.
struct StartTolerance {
  double translation_m = 3e-3;
  double rotation_deg = 0.3;
};

// The cause of a start the arm cannot hold (arm.home_at desired): outside its workspace.
inline constexpr const char* kOutOfReach = "start out of the arm's reach";

struct StartOutcome {
  bool success = false;
  // "none" on success; otherwise the controller's reason ("interaction matrix ill-conditioned",
  // "features: <status>", "tracking lost", …), "joint limit", "arm singularity", "object out of
  // view", "stall" (iteration limit), "converged elsewhere", "setup refused".
  std::string cause = "none";
  std::string detail;  // the stop reason, the setup error, the joint at its limit, the visible fraction
  int iterations = 0;  // iterations run
  int converged_at = -1;  // first iteration the controller reported convergence, −1: never
  // First iteration from which the true camera stayed within the tolerance to the end, −1: it
  // did not end there. The time to the pose, also when the controller never says so (its
  // convergence threshold below the measurement noise).
  int settled_at = -1;
  bool controller_converged = false;  // it reported convergence and still did at the end
  double translation_error_mm = 0.0;  // final, true camera against the desired one
  double rotation_error_deg = 0.0;
  double min_visible_fraction = 1.0;
  double initial_error_norm = 0.0;  // ‖s − s*‖ of the first and the last step: a growing error is a
  double final_error_norm = 0.0;    // divergence, whatever stopped it
  double wall_s = 0.0;  // the run's wall-clock time, setup included
};

// Runs the scenario's closed loop in this process, without pictures, and classifies its end.
StartOutcome run_start(const Scenario& scenario, const StartTolerance& tolerance);

}  // namespace vservo::sil
