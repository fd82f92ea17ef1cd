#include "vservo/points/corner_detection_parameters.hpp"

#include <cmath>
#include <string>

namespace vservo::points {

namespace {

ParameterError error(const std::string& field, const std::string& rule, double value) {
  const std::string name = "CornerDetectionParameters." + field;
  std::string shown = std::to_string(value);
  if (std::isfinite(value) && value == std::floor(value)) shown = std::to_string(static_cast<long long>(value));
  return {name, name + " " + rule + ", got " + shown};
}

}  // namespace

std::optional<ParameterError> validate(const CornerDetectionParameters& p) {
  if (p.response != CornerResponse::harris && p.response != CornerResponse::shi_tomasi) {
    return error("response", "must be harris or shi_tomasi", static_cast<double>(p.response));
  }
  if (p.max_corners < 1) return error("max_corners", "must be at least 1", p.max_corners);
  if (!(p.quality_level > 0.0 && p.quality_level < 1.0)) {
    return error("quality_level", "must be in (0, 1)", p.quality_level);
  }
  if (!(std::isfinite(p.min_distance_px) && p.min_distance_px >= 0.0)) {
    return error("min_distance_px", "must be finite and non-negative", p.min_distance_px);
  }
  if (p.block_size < 3 || p.block_size % 2 == 0 || p.block_size > 31) {
    return error("block_size", "must be odd and within 3..31", p.block_size);
  }
  if (!(p.harris_k > 0.0 && p.harris_k < 0.25)) {
    // k ≥ 1/4 makes R = det − k trace² negative for every tensor (det ≤ trace²/4).
    return error("harris_k", "must be in (0, 0.25)", p.harris_k);
  }
  if (p.subpixel_half_window < 1 || p.subpixel_half_window > 15) {
    return error("subpixel_half_window", "must be within 1..15", p.subpixel_half_window);
  }
  if (p.subpixel_max_iterations < 1) {
    return error("subpixel_max_iterations", "must be at least 1", p.subpixel_max_iterations);
  }
  if (!(std::isfinite(p.subpixel_epsilon_px) && p.subpixel_epsilon_px > 0.0)) {
    return error("subpixel_epsilon_px", "must be positive and finite", p.subpixel_epsilon_px);
  }
  return std::nullopt;
}

}  // namespace vservo::points
