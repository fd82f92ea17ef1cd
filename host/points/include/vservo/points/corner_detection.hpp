// Corners of an 8-bit grey image: Harris or Shi–Tomasi responses, non-maximum suppression with a
// minimum distance and a relative quality (cv::goodFeaturesToTrack), optionally refined to
// sub-pixel precision by cv::cornerSubPix (the corner is where the image gradients around it are
// orthogonal to the vectors from it: Σ ∇I ∇Iᵀ (q − p) = 0, solved iteratively). Pixel (u, v) =
// (column, row), centres at integers.
#pragma once

#include <optional>
#include <vector>

#include <opencv2/core.hpp>

#include "vservo/points/corner_detection_parameters.hpp"

namespace vservo::points {

struct CornerDetection {
  std::vector<cv::Point2f> corners;  // strongest first
  std::optional<ParameterError> error;  // set (and corners empty) when nothing could be detected
};

// `mask`: optional, non-zero where corners may be found (same size as the image).
CornerDetection detect_corners(const cv::Mat1b& image, const CornerDetectionParameters& parameters,
                               const cv::Mat1b& mask = cv::Mat1b());

}  // namespace vservo::points
