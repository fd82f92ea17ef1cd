// The parameters of the point-set tracker (point_set_tracker.hpp) and their validation.
#pragma once

#include <cstdint>
#include <optional>

#include "vservo/points/frame_tracking.hpp"
#include "vservo/points/parameter_error.hpp"

namespace vservo::points {

// Where each frame's windows come from.
enum class TemplateSource : std::uint8_t {
  // The desired image warped by the previous frame's homography (desired → previous image): the
  // windows always show the desired appearance, seen as the object was last seen, so matching
  // errors do not accumulate from frame to frame (integer SSD would otherwise drift by up to
  // ½ px a frame, and never follow a motion slower than ½ px a frame).
  predicted_view,
  // The previous image around each point's previous position: classic frame-to-frame tracking;
  // for Lucas–Kanade its small sub-pixel errors add up over a sequence.
  previous_image,
};

struct PointSetTrackerParameters {
  FrameTrackingParameters tracking;
  TemplateSource templates = TemplateSource::predicted_view;
  // A tracked point farther than this from the homography RANSAC fits to the set is an outlier,
  // and a re-acquired point must be found within it of its prediction. It is the tracker's own
  // accuracy plus a margin (point_set_defaults): integer SSD is within ½ px of the truth in u and
  // v (0.71 px), Lucas–Kanade within a tenth; a window partly hidden by an occluder's edge moves
  // its point by more, and is then an outlier rather than a measurement.
  double ransac_threshold_px = 0.3;
  // A tracked point whose window residual exceeds this many times the set's median residual is
  // taken as lost: matched windows of one image differ by the same noise and resampling, while a
  // window partly hidden (an occluder's edge, a highlight) differs by the hidden part's contrast —
  // and its position, pulled by the occluder, may still fit the homography within the threshold.
  double residual_outlier_ratio = 2.5;
  // The set is tracking while at least max(min_inliers, ceil(min_inlier_fraction · N)) of its N
  // points are measured inliers of the homography; otherwise it is lost.
  int min_inliers = 4;  // the least a homography needs
  double min_inlier_fraction = 0.5;
  // The first image (and each one after the set was lost): ORB matches to the desired image.
  int orb_features = 1500;
  double orb_ratio = 0.75;  // Lowe's ratio test on the two nearest Hamming distances
  double orb_ransac_threshold_px = 3.0;
  int min_orb_inliers = 15;
};

std::optional<ParameterError> validate(const PointSetTrackerParameters& parameters);

// The defaults for a tracking method: its RANSAC threshold (SSD 1.5 px, KLT 0.3 px, the default).
PointSetTrackerParameters point_set_defaults(TrackingMethod method);

}  // namespace vservo::points
