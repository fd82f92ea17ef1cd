// Reading a scenario file (YAML through cv::FileStorage; docs/scenarios.md). Every field is
// optional unless the documentation says otherwise, every value is range-checked, and an unknown
// field is an error, so a typo does not silently run the default.
#pragma once

#include <stdexcept>
#include <string>

#include "vservo/host/field_reader.hpp"
#include "vservo/sil/scenario.hpp"

namespace vservo::sil {

// A scenario file that cannot be used; what() names the file and the field (host/field_reader.hpp).
using ScenarioError = SettingsError;

Scenario load_scenario(const std::string& path);

}  // namespace vservo::sil
