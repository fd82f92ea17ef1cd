// The parameters of the corner detector (paper §2.3: "points extracted using Harris detector"),
// with OpenCV's defaults where it has one, and their validation.
#pragma once

#include <cstdint>
#include <optional>

#include "vservo/points/parameter_error.hpp"

namespace vservo::points {

// Harris: R = det M − k (trace M)²; Shi–Tomasi: R = λ_min(M); M the structure tensor (the
// gradients' products summed over a block_size × block_size window; Harris & Stephens 1988,
// Shi & Tomasi 1994).
enum class CornerResponse : std::uint8_t { harris, shi_tomasi };

struct CornerDetectionParameters {
  CornerResponse response = CornerResponse::harris;
  int max_corners = 50;
  // A corner is kept when its response is at least quality_level × the strongest one's.
  double quality_level = 0.01;
  double min_distance_px = 10.0;  // between two kept corners (the weaker one goes)
  int block_size = 3;             // side of the structure tensor's window, odd
  double harris_k = 0.04;         // Harris only
  bool subpixel = true;           // refine by cv::cornerSubPix
  int subpixel_half_window = 4;   // cornerSubPix's window is (2w + 1)²
  int subpixel_max_iterations = 40;
  double subpixel_epsilon_px = 1e-3;  // stop when a step moves the corner less
};

// The first field out of its domain, or nothing.
std::optional<ParameterError> validate(const CornerDetectionParameters& parameters);

}  // namespace vservo::points
