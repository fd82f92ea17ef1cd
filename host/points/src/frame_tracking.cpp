#include "vservo/points/frame_tracking.hpp"

namespace vservo::points {

std::optional<ParameterError> validate(const FrameTrackingParameters& parameters) {
  switch (parameters.method) {
    case TrackingMethod::ssd:
      return validate(parameters.ssd);
    case TrackingMethod::klt:
      return validate(parameters.klt);
  }
  return ParameterError{"FrameTrackingParameters.method", "FrameTrackingParameters.method must be ssd or klt"};
}

std::vector<PointTrack> track_points(const cv::Mat1b& previous, const cv::Mat1b& next,
                                     const std::vector<cv::Point2f>& points,
                                     const FrameTrackingParameters& parameters) {
  if (parameters.method == TrackingMethod::ssd) return track_ssd(previous, next, points, parameters.ssd);
  return track_klt(previous, next, points, parameters.klt);
}

int tracking_margin(const FrameTrackingParameters& parameters) {
  if (parameters.method == TrackingMethod::ssd) return parameters.ssd.half_window + parameters.ssd.search_radius;
  // The window's half side at the coarsest level, in pixels of the image.
  int reach = parameters.klt.window_size / 2 + 1;
  for (int level = 0; level < parameters.klt.pyramid_levels; ++level) reach *= 2;
  return reach;
}

}  // namespace vservo::points
