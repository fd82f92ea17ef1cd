// The per-iteration CSV log of a run (docs/scenarios.md, "Output"), the same columns for every host:
// one header line, one line per iteration, SI units (m, rad, m/s, rad/s) unless a column name says
// otherwise; what a run cannot know (the feature errors over CAN, the camera pose of real images)
// is written nan.
#pragma once

#include <array>
#include <ostream>
#include <string>
#include <vector>

#include "vservo/core/feature_set.hpp"
#include "vservo/runner/iteration_record.hpp"

namespace vservo::runner {

using FeatureNames = std::array<std::string, 6>;

// xn, yn, an, the two invariants by name, alpha: the features' names for columns and legends.
FeatureNames feature_names(const FeatureConfig& config);
// The moment features where the controller's choice of invariants is not known (over the bus).
FeatureNames moment_feature_names();
// The 2½D servo's features (x, y, log(Z/Z*), θu).
FeatureNames pose_feature_names();

void write_run_csv(const std::vector<IterationRecord>& records, const FeatureNames& names, std::ostream& out);

}  // namespace vservo::runner
