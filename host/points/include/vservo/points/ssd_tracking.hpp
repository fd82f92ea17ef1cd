// Block matching by the sum of squared differences at integer pixels (paper §2.3: points
// "tracked using a SSD algorithm"): the (2h + 1)² window around each point's pixel in the first
// image is compared with every window of the second whose centre is within ±search_radius, and
// the point moves by the integer shift of the least SSD,
//
//   d* = argmin_d Σ_{|k|∞ ≤ h} (I₁(c + d + k) − I₀(c + k))²,  c = round(p),  p' = p + d*.
//
// The search runs as cv::matchTemplate(TM_SQDIFF) on the search area only (Σ I₁² by running
// sums, the cross term by correlation), which is what makes it fast.
#pragma once

#include <optional>
#include <vector>

#include <opencv2/core.hpp>

#include "vservo/points/parameter_error.hpp"
#include "vservo/points/point_track.hpp"

namespace vservo::points {

struct SsdParameters {
  int half_window = 7;     // h: 15 × 15 windows
  int search_radius = 12;  // shifts up to ±12 px in u and v
  // A match whose RMS grey-level difference exceeds this is lost (occluded or changed): above
  // sensor noise and resampling (a few levels), far below an occluder's contrast.
  double max_rms_residual = 20.0;
  // A window whose grey levels vary less than this (standard deviation) has no position to find.
  double min_window_contrast = 4.0;
};

std::optional<ParameterError> validate(const SsdParameters& parameters);

// Tracks `points` (pixels of `previous`) into `next`. Same size images not required. Parameters
// must be valid (validate); an invalid set loses every point.
std::vector<PointTrack> track_ssd(const cv::Mat1b& previous, const cv::Mat1b& next,
                                  const std::vector<cv::Point2f>& points, const SsdParameters& parameters);

}  // namespace vservo::points
