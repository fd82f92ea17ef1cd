// Why a parameter set or an input cannot be used: the field it is about and a sentence that names
// it and its value. Returned as a value by every validation of host/points (never thrown).
#pragma once

#include <string>

namespace vservo::points {

struct ParameterError {
  std::string field;    // e.g. "CornerDetectionParameters.block_size"
  std::string message;  // e.g. "CornerDetectionParameters.block_size must be odd and at least 3, got 4"
};

}  // namespace vservo::points
