#include "vservo/points/ssd_tracking.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <opencv2/imgproc.hpp>

namespace vservo::points {

std::optional<ParameterError> validate(const SsdParameters& p) {
  const auto error = [](const std::string& field, const std::string& rule, double value) {
    const std::string name = "SsdParameters." + field;
    return ParameterError{name, name + " " + rule + ", got " + std::to_string(value)};
  };
  if (p.half_window < 1 || p.half_window > 32) return error("half_window", "must be within 1..32", p.half_window);
  if (p.search_radius < 1 || p.search_radius > 128) {
    return error("search_radius", "must be within 1..128", p.search_radius);
  }
  if (!(std::isfinite(p.max_rms_residual) && p.max_rms_residual > 0.0)) {
    return error("max_rms_residual", "must be positive and finite", p.max_rms_residual);
  }
  if (!(std::isfinite(p.min_window_contrast) && p.min_window_contrast >= 0.0)) {
    return error("min_window_contrast", "must be finite and non-negative", p.min_window_contrast);
  }
  return std::nullopt;
}

namespace {

PointTrack lost(const cv::Point2f& start, TrackLoss why) {
  PointTrack track;
  track.position = start;
  track.loss = why;
  return track;
}

}  // namespace

std::vector<PointTrack> track_ssd(const cv::Mat1b& previous, const cv::Mat1b& next,
                                  const std::vector<cv::Point2f>& points, const SsdParameters& parameters) {
  std::vector<PointTrack> tracks;
  if (validate(parameters)) {
    tracks.resize(points.size());
    std::transform(points.begin(), points.end(), tracks.begin(),
                   [](const cv::Point2f& p) { return lost(p, TrackLoss::not_converged); });
    return tracks;
  }
  tracks.reserve(points.size());
  const int h = parameters.half_window;
  const int side = 2 * h + 1;
  const double pixels = static_cast<double>(side) * side;
  const cv::Rect previous_area(0, 0, previous.cols, previous.rows);
  const cv::Rect next_area(0, 0, next.cols, next.rows);
  cv::Mat1f scores;
  for (const cv::Point2f& p : points) {
    if (!(std::isfinite(p.x) && std::isfinite(p.y)) || std::abs(p.x) > 1e6F || std::abs(p.y) > 1e6F) {
      tracks.push_back(lost(p, TrackLoss::outside_image));
      continue;
    }
    const cv::Point centre(static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y)));
    const cv::Rect window(centre.x - h, centre.y - h, side, side);
    if ((window & previous_area) != window) {
      tracks.push_back(lost(p, TrackLoss::outside_image));
      continue;
    }
    const cv::Mat1b templ = previous(window);
    cv::Scalar mean;
    cv::Scalar deviation;
    cv::meanStdDev(templ, mean, deviation);
    if (deviation[0] < parameters.min_window_contrast) {
      tracks.push_back(lost(p, TrackLoss::flat_window));
      continue;
    }
    const int reach = h + parameters.search_radius;
    const cv::Rect search = cv::Rect(centre.x - reach, centre.y - reach, 2 * reach + 1, 2 * reach + 1) & next_area;
    if (search.width < side || search.height < side) {
      tracks.push_back(lost(p, TrackLoss::outside_image));
      continue;
    }
    cv::matchTemplate(next(search), templ, scores, cv::TM_SQDIFF);
    double least = 0.0;
    cv::Point best;
    cv::minMaxLoc(scores, &least, nullptr, &best, nullptr);
    const cv::Point shift = search.tl() + best + cv::Point(h, h) - centre;
    PointTrack track;
    track.position = p + cv::Point2f(static_cast<float>(shift.x), static_cast<float>(shift.y));
    // TM_SQDIFF's float sums may come out a little below zero at an exact match.
    const double rms = std::sqrt(std::max(least, 0.0) / pixels);
    track.residual_grey = static_cast<float>(rms);
    if (rms > parameters.max_rms_residual) {
      track.status = TrackStatus::lost;
      track.loss = TrackLoss::residual;
    } else {
      track.status = TrackStatus::tracked;
      track.quality = static_cast<float>(1.0 - rms / parameters.max_rms_residual);
    }
    tracks.push_back(track);
  }
  return tracks;
}

}  // namespace vservo::points
