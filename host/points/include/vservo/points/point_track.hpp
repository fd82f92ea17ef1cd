// What a frame-to-frame tracker says of one point: where it went, whether it is trusted, why not,
// and how well its window matched.
#pragma once

#include <cstdint>

#include <opencv2/core.hpp>

namespace vservo::points {

enum class TrackStatus : std::uint8_t { tracked, lost };

enum class TrackLoss : std::uint8_t {
  none,
  outside_image,     // the window (or the search area) leaves the image
  flat_window,       // too little contrast in the window to locate anything
  residual,          // the best match differs too much from the window (occluded, changed)
  not_converged,     // Lucas–Kanade found no solution (singular gradients, left the image)
  forward_backward,  // tracked back, the point does not return to where it started
};

struct PointTrack {
  cv::Point2f position;  // in the next image; the start position when lost
  TrackStatus status = TrackStatus::lost;
  TrackLoss loss = TrackLoss::none;
  // 1 for a perfect match, falling linearly to 0 at the tracker's residual limit (0 when lost).
  float quality = 0.0F;
  float residual_grey = 0.0F;       // SSD: RMS grey-level difference; KLT: mean absolute difference
  float forward_backward_px = 0.0F;  // KLT only: distance between the start and the tracked-back point
};

}  // namespace vservo::points
