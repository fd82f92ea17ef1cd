// The two frame-to-frame trackers behind one call, chosen by a parameter: integer SSD block
// matching (the paper's) or sub-pixel pyramidal Lucas–Kanade.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <opencv2/core.hpp>

#include "vservo/points/klt_tracking.hpp"
#include "vservo/points/parameter_error.hpp"
#include "vservo/points/point_track.hpp"
#include "vservo/points/ssd_tracking.hpp"

namespace vservo::points {

enum class TrackingMethod : std::uint8_t { ssd, klt };

struct FrameTrackingParameters {
  TrackingMethod method = TrackingMethod::klt;
  SsdParameters ssd;
  KltParameters klt;
};

// Validates the chosen method's parameters only.
std::optional<ParameterError> validate(const FrameTrackingParameters& parameters);

std::vector<PointTrack> track_points(const cv::Mat1b& previous, const cv::Mat1b& next,
                                     const std::vector<cv::Point2f>& points,
                                     const FrameTrackingParameters& parameters);

// The margin (px) around the points a tracker reads in the images: its window plus its reach.
int tracking_margin(const FrameTrackingParameters& parameters);

}  // namespace vservo::points
