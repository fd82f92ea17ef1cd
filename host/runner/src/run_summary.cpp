#include "vservo/runner/run_summary.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "vservo/host/json_writer.hpp"

namespace vservo::runner {

void summarise_records(const std::vector<IterationRecord>& records, RunSummary& summary) {
  constexpr double kRadToDeg = 180.0 / M_PI;
  summary.iterations = static_cast<int>(records.size());
  if (records.empty()) return;
  std::vector<double> measure_ms;
  measure_ms.reserve(records.size());
  for (const IterationRecord& r : records) {
    measure_ms.push_back(r.measure_ms);
    summary.peak_translation_speed_m_s = std::max(summary.peak_translation_speed_m_s, r.velocity.head<3>().norm());
    summary.peak_rotation_speed_deg_s =
        std::max(summary.peak_rotation_speed_deg_s, r.velocity.tail<3>().norm() * kRadToDeg);
    summary.min_visible_fraction = std::min(summary.min_visible_fraction, r.visible_fraction);
  }
  std::nth_element(measure_ms.begin(), measure_ms.begin() + static_cast<std::ptrdiff_t>(measure_ms.size() / 2),
                   measure_ms.end());
  summary.median_measure_ms = measure_ms[measure_ms.size() / 2];
  const IterationRecord& first = records.front();
  const IterationRecord& last = records.back();
  summary.initial_translation_error_mm = first.translation_error_m * 1e3;
  summary.initial_rotation_error_deg = first.rotation_error_rad * kRadToDeg;
  summary.final_translation_error_mm = last.translation_error_m * 1e3;
  summary.final_rotation_error_deg = last.rotation_error_rad * kRadToDeg;
  summary.final_error_norm = last.error_norm;
  summary.final_state = protocol::to_string(last.state);
  summary.fault = protocol::to_string(last.fault);
}

void write_summary_json(const RunSummary& s, std::ostream& out) {
  JsonWriter json(out);
  json.begin_object();
  json.key("scenario").value(s.scenario);
  json.key("converged").value(s.converged);
  json.key("iterations").value(s.iterations);
  json.key("converged_at_iteration").value(s.converged_at);
  json.key("stop_reason").value(s.stop_reason);
  json.key("final_state").value(s.final_state);
  json.key("fault").value(s.fault);
  json.key("final_translation_error_mm").value(s.final_translation_error_mm);
  json.key("final_rotation_error_deg").value(s.final_rotation_error_deg);
  json.key("final_error_norm").value(s.final_error_norm);
  json.key("peak_translation_speed_m_s").value(s.peak_translation_speed_m_s);
  json.key("peak_rotation_speed_deg_s").value(s.peak_rotation_speed_deg_s);
  json.key("initial_translation_error_mm").value(s.initial_translation_error_mm);
  json.key("initial_rotation_error_deg").value(s.initial_rotation_error_deg);
  json.key("min_visible_fraction").value(s.min_visible_fraction);
  json.key("invariants").value(s.invariants);
  json.key("desired_condition_number").value(s.desired_condition_number);
  json.key("median_measure_ms").value(s.median_measure_ms);
  json.end_object();
  out << '\n';
}

}  // namespace vservo::runner
