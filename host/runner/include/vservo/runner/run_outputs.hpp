// What every host writes after a run (docs/scenarios.md, "Output"): log.csv, summary.json and,
// when asked, the pictures of run_plots.hpp, into one folder (created if needed).
#pragma once

#include <string>
#include <vector>

#include "vservo/runner/run_plots.hpp"
#include "vservo/runner/run_summary.hpp"

namespace vservo::runner {

// Throws std::runtime_error naming the folder or file that could not be written.
void write_run_outputs(const std::string& dir, const std::vector<IterationRecord>& records, const RunSummary& summary,
                       const RunPictures& pictures, bool plots);

}  // namespace vservo::runner
