#include "vservo/points/klt_tracking.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

namespace vservo::points {

std::optional<ParameterError> validate(const KltParameters& p) {
  const auto error = [](const std::string& field, const std::string& rule, double value) {
    const std::string name = "KltParameters." + field;
    return ParameterError{name, name + " " + rule + ", got " + std::to_string(value)};
  };
  if (p.window_size < 5 || p.window_size % 2 == 0 || p.window_size > 101) {
    return error("window_size", "must be odd and within 5..101", p.window_size);
  }
  if (p.pyramid_levels < 0 || p.pyramid_levels > 8) {
    return error("pyramid_levels", "must be within 0..8", p.pyramid_levels);
  }
  if (p.max_iterations < 1) return error("max_iterations", "must be at least 1", p.max_iterations);
  if (!(std::isfinite(p.epsilon_px) && p.epsilon_px > 0.0)) {
    return error("epsilon_px", "must be positive and finite", p.epsilon_px);
  }
  if (!(std::isfinite(p.min_eigen_threshold) && p.min_eigen_threshold >= 0.0)) {
    return error("min_eigen_threshold", "must be finite and non-negative", p.min_eigen_threshold);
  }
  if (!(std::isfinite(p.max_forward_backward_px) && p.max_forward_backward_px > 0.0)) {
    return error("max_forward_backward_px", "must be positive and finite", p.max_forward_backward_px);
  }
  if (!(std::isfinite(p.presmooth_sigma_px) && p.presmooth_sigma_px >= 0.0 && p.presmooth_sigma_px <= 5.0)) {
    return error("presmooth_sigma_px", "must be within [0, 5]", p.presmooth_sigma_px);
  }
  if (!(std::isfinite(p.max_mean_residual) && p.max_mean_residual > 0.0)) {
    return error("max_mean_residual", "must be positive and finite", p.max_mean_residual);
  }
  return std::nullopt;
}

std::vector<PointTrack> track_klt(const cv::Mat1b& previous, const cv::Mat1b& next,
                                  const std::vector<cv::Point2f>& points, const KltParameters& parameters) {
  std::vector<PointTrack> tracks(points.size());
  for (std::size_t k = 0; k < points.size(); ++k) {
    tracks[k].position = points[k];
    tracks[k].loss = TrackLoss::not_converged;
  }
  if (points.empty() || validate(parameters) || previous.empty() || previous.size() != next.size()) return tracks;
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (!(std::isfinite(points[k].x) && std::isfinite(points[k].y))) return tracks;
  }
  // Both pyramids once, for the forward and the backward pass.
  const cv::Size window(parameters.window_size, parameters.window_size);
  std::vector<cv::Mat> previous_pyramid;
  std::vector<cv::Mat> next_pyramid;
  // The smoothed images are buffers of their own: a cv::Mat assigned from the caller's image
  // shares its pixels, and GaussianBlur into it would smooth the caller's (const) frame in place.
  cv::Mat1b previous_smooth;
  cv::Mat1b next_smooth;
  if (parameters.presmooth_sigma_px > 0.0) {
    cv::GaussianBlur(previous, previous_smooth, cv::Size(), parameters.presmooth_sigma_px);
    cv::GaussianBlur(next, next_smooth, cv::Size(), parameters.presmooth_sigma_px);
  } else {
    previous_smooth = previous;
    next_smooth = next;
  }
  const int levels =
      std::min(cv::buildOpticalFlowPyramid(previous_smooth, previous_pyramid, window, parameters.pyramid_levels),
               cv::buildOpticalFlowPyramid(next_smooth, next_pyramid, window, parameters.pyramid_levels));
  const cv::TermCriteria criteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, parameters.max_iterations,
                                  parameters.epsilon_px);
  std::vector<cv::Point2f> forward;
  std::vector<unsigned char> forward_found;
  std::vector<float> forward_residual;
  cv::calcOpticalFlowPyrLK(previous_pyramid, next_pyramid, points, forward, forward_found, forward_residual, window,
                           levels, criteria, 0, parameters.min_eigen_threshold);
  std::vector<cv::Point2f> backward = points;
  std::vector<unsigned char> backward_found;
  std::vector<float> backward_residual;
  cv::calcOpticalFlowPyrLK(next_pyramid, previous_pyramid, forward, backward, backward_found, backward_residual,
                           window, levels, criteria, cv::OPTFLOW_USE_INITIAL_FLOW, parameters.min_eigen_threshold);
  const cv::Rect2f inside(-0.5F, -0.5F, static_cast<float>(next.cols), static_cast<float>(next.rows));
  for (std::size_t k = 0; k < points.size(); ++k) {
    PointTrack& track = tracks[k];
    if (forward_found[k] == 0) continue;  // not_converged
    track.position = forward[k];
    track.residual_grey = forward_residual[k];
    if (!inside.contains(forward[k])) {
      track.loss = TrackLoss::outside_image;
      continue;
    }
    if (forward_residual[k] > parameters.max_mean_residual) {
      track.loss = TrackLoss::residual;
      continue;
    }
    const float round_trip = static_cast<float>(cv::norm(backward[k] - points[k]));
    track.forward_backward_px = round_trip;
    if (backward_found[k] == 0 || !(round_trip <= parameters.max_forward_backward_px)) {
      track.loss = TrackLoss::forward_backward;
      continue;
    }
    track.status = TrackStatus::tracked;
    track.loss = TrackLoss::none;
    track.quality = static_cast<float>(1.0 - forward_residual[k] / parameters.max_mean_residual);
  }
  return tracks;
}

}  // namespace vservo::points
