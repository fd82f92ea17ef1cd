// What a run achieved, as summary.json reports it (docs/scenarios.md, "Output").
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "vservo/runner/iteration_record.hpp"

namespace vservo::runner {

struct RunSummary {
  std::string scenario;
  bool converged = false;  // the controller reported convergence (‖s − s*‖ below its threshold)
  int iterations = 0;      // iterations run
  int converged_at = -1;   // first iteration in the converged state, −1 if never
  std::string stop_reason;
  std::string final_state;
  std::string fault;
  double final_translation_error_mm = 0.0;
  double final_rotation_error_deg = 0.0;
  double final_error_norm = 0.0;
  double peak_translation_speed_m_s = 0.0;
  double peak_rotation_speed_deg_s = 0.0;
  double initial_translation_error_mm = 0.0;
  double initial_rotation_error_deg = 0.0;
  double min_visible_fraction = 1.0;
  std::string invariants;  // the pair the controller chose (known in-process only)
  double desired_condition_number = 0.0;
  double median_measure_ms = 0.0;  // of the images' measurements
};

// Peak speeds, final errors and timing from the records; the rest is the caller's. The pose errors
// are those of the records with ground truth (zero without).
void summarise_records(const std::vector<IterationRecord>& records, RunSummary& summary);
void write_summary_json(const RunSummary& summary, std::ostream& out);

}  // namespace vservo::runner
