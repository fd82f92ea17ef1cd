// The scalar the in-process controller of a simulation computes in (scenario key
// run.controller_scalar, vs-sim --scalar): double (the default), float, or the fixed-point format
// of cores without an FPU (app::FixedScalar, Q11.20).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace vservo::sil {

enum class ControllerScalar : std::uint8_t { double_precision, single_precision, fixed_point };

// The names a scenario file and vs-sim take, in the enumeration's order.
inline constexpr const char* kControllerScalarNames[] = {"double", "float", "fixed"};

constexpr const char* to_string(ControllerScalar scalar) {
  return kControllerScalarNames[static_cast<int>(scalar)];
}

inline std::optional<ControllerScalar> controller_scalar_named(const std::string& name) {
  for (int k = 0; k < 3; ++k) {
    if (name == kControllerScalarNames[k]) return static_cast<ControllerScalar>(k);
  }
  return std::nullopt;
}

}  // namespace vservo::sil
