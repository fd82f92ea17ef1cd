#include "vservo/points/point_set_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>
#include <utility>

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

#include "vservo/points/predicted_view.hpp"

namespace vservo::points {

namespace {

constexpr int kRansacIterations = 2000;
constexpr double kRansacConfidence = 0.995;

std::size_t needed_inliers(const PointSetTrackerParameters& parameters, std::size_t points) {
  const auto by_fraction = static_cast<std::size_t>(std::ceil(parameters.min_inlier_fraction * static_cast<double>(points)));
  return std::max(static_cast<std::size_t>(parameters.min_inliers), by_fraction);
}

// ratio × the median residual of the tracked points (infinite when none is tracked).
float residual_bound(const std::vector<PointTrack>& tracks, double ratio) {
  std::vector<float> residuals;
  for (const PointTrack& t : tracks) {
    if (t.status == TrackStatus::tracked) residuals.push_back(t.residual_grey);
  }
  if (residuals.empty()) return std::numeric_limits<float>::infinity();
  const auto middle = residuals.begin() + static_cast<std::ptrdiff_t>(residuals.size() / 2);
  std::nth_element(residuals.begin(), middle, residuals.end());
  // A floor of one grey level: noise-free images match to a fraction of a level everywhere.
  return static_cast<float>(ratio * std::max(1.0, static_cast<double>(*middle)));
}

template <typename T>
std::vector<T> pick(const std::vector<T>& values, const std::vector<std::size_t>& which) {
  std::vector<T> out(which.size());
  std::transform(which.begin(), which.end(), out.begin(), [&values](std::size_t k) { return values[k]; });
  return out;
}

}  // namespace

PointSetTrackerCreation PointSetTracker::create(const cv::Mat1b& desired_image,
                                                const std::vector<cv::Point2f>& desired_points,
                                                const PointSetTrackerParameters& parameters) {
  PointSetTrackerCreation creation;
  if (auto invalid = validate(parameters)) {
    creation.error = std::move(invalid);
    return creation;
  }
  if (desired_image.empty()) {
    creation.error = ParameterError{"desired_image", "the desired image is empty"};
    return creation;
  }
  if (desired_points.size() < 4) {
    creation.error = ParameterError{"desired_points", "a point set needs at least 4 desired points (a homography), got " +
                                                          std::to_string(desired_points.size())};
    return creation;
  }
  const cv::Rect2f inside(0.0F, 0.0F, static_cast<float>(desired_image.cols - 1), static_cast<float>(desired_image.rows - 1));
  for (std::size_t k = 0; k < desired_points.size(); ++k) {
    const cv::Point2f& p = desired_points[k];
    if (!(std::isfinite(p.x) && std::isfinite(p.y) && p.x >= inside.x && p.y >= inside.y &&
          p.x <= inside.br().x && p.y <= inside.br().y)) {
      creation.error = ParameterError{"desired_points",
                                      "desired_points[" + std::to_string(k) + "] = (" + std::to_string(p.x) + ", " +
                                          std::to_string(p.y) + ") is not a pixel of the desired image"};
      return creation;
    }
  }
  creation.tracker = PointSetTracker(desired_image, desired_points, parameters);
  return creation;
}

PointSetTracker::PointSetTracker(const cv::Mat1b& desired_image, std::vector<cv::Point2f> desired_points,
                                 const PointSetTrackerParameters& parameters)
    : desired_image_(desired_image.clone()),
      desired_points_(std::move(desired_points)),
      parameters_(parameters),
      matcher_(desired_image_, parameters.orb_features, parameters.orb_ratio, parameters.orb_ransac_threshold_px,
               parameters.min_orb_inliers) {}

void PointSetTracker::reset() {
  homography_.reset();
  previous_image_.release();
  previous_pixels_.clear();
  previous_measured_.clear();
}

std::vector<cv::Point2f> PointSetTracker::predict(const cv::Matx33d& homography) const {
  std::vector<cv::Point2f> predicted;
  cv::perspectiveTransform(desired_points_, predicted, cv::Mat(homography));
  return predicted;
}

void PointSetTracker::track_from_prediction(const cv::Mat1b& image, const cv::Matx33d& homography,
                                            const std::vector<std::size_t>& which,
                                            std::vector<PointTrack>& tracks) const {
  if (which.empty()) return;
  const std::vector<cv::Point2f> predicted = pick(predict(homography), which);
  for (std::size_t i = 0; i < which.size(); ++i) {
    tracks[which[i]] = PointTrack{};
    tracks[which[i]].position = predicted[i];
    tracks[which[i]].loss = TrackLoss::outside_image;
  }
  constexpr int kMarginSlack = 2;  // px beyond the tracker's reach, for the rounding of windows
  const PredictedView view = predict_view(desired_image_, homography, predicted,
                                          tracking_margin(parameters_.tracking) + kMarginSlack, image.size());
  if (view.region.empty()) return;
  const cv::Point2f corner(static_cast<float>(view.region.x), static_cast<float>(view.region.y));
  std::vector<cv::Point2f> local;
  local.reserve(predicted.size());
  for (const cv::Point2f& p : predicted) local.push_back(p - corner);
  const std::vector<PointTrack> found = track_points(view.view, image(view.region), local, parameters_.tracking);
  for (std::size_t i = 0; i < which.size(); ++i) {
    PointTrack track = found[i];
    track.position += corner;
    tracks[which[i]] = track;
  }
}

PointSetFrame PointSetTracker::lose(std::string reason) {
  reset();
  PointSetFrame frame;
  frame.state = PointSetState::lost;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  frame.pixels.assign(desired_points_.size(), cv::Point2f(nan, nan));
  frame.origins.assign(desired_points_.size(), PointOrigin::lost);
  frame.quality.assign(desired_points_.size(), 0.0F);
  frame.reason = std::move(reason);
  return frame;
}

PointSetFrame PointSetTracker::track(const cv::Mat1b& image) {
  if (image.empty()) return lose("empty image");
  const bool matching = !homography_.has_value();
  if (matching) {
    const PlanarMatch match = matcher_.match(image);
    if (!match.homography) {
      return lose("the object was not found by matching: " + std::to_string(match.inliers) + " RANSAC inliers of " +
                  std::to_string(match.matches) + " ORB matches, " + std::to_string(parameters_.min_orb_inliers) +
                  " needed");
    }
    homography_ = match.homography;
  }
  const std::size_t n = desired_points_.size();
  std::vector<PointTrack> tracks(n);
  std::vector<std::size_t> everyone(n);
  std::iota(everyone.begin(), everyone.end(), std::size_t{0});
  const bool from_previous = !matching && parameters_.templates == TemplateSource::previous_image &&
                             previous_image_.size() == image.size() && previous_pixels_.size() == n;
  if (!from_previous) {
    track_from_prediction(image, *homography_, everyone, tracks);
  } else {
    // Points measured in the previous image are tracked from it; the others (occluded there) from
    // the prediction, since the previous image shows whatever hid them.
    std::vector<std::size_t> measured;
    std::vector<std::size_t> unmeasured;
    for (std::size_t k = 0; k < n; ++k) {
      if (previous_measured_[k]) {
        measured.push_back(k);
      } else {
        unmeasured.push_back(k);
      }
    }
    const std::vector<PointTrack> found =
        track_points(previous_image_, image, pick(previous_pixels_, measured), parameters_.tracking);
    auto next_found = found.begin();
    for (const std::size_t k : measured) tracks[k] = *next_found++;
    track_from_prediction(image, *homography_, unmeasured, tracks);
  }

  // Appearance outliers: a residual far above the set's median is a window partly hidden.
  const float residual_limit = residual_bound(tracks, parameters_.residual_outlier_ratio);
  for (PointTrack& t : tracks) {
    if (t.status == TrackStatus::tracked && t.residual_grey > residual_limit) {
      t.status = TrackStatus::lost;
      t.loss = TrackLoss::residual;
    }
  }

  // The homography of the tracked points, by RANSAC: outliers are points that moved unlike the plane.
  const std::size_t needed = needed_inliers(parameters_, n);
  std::vector<std::size_t> tracked;
  for (std::size_t k = 0; k < n; ++k) {
    if (tracks[k].status == TrackStatus::tracked) tracked.push_back(k);
  }
  if (tracked.size() < needed) {
    return lose(std::to_string(tracked.size()) + " of " + std::to_string(n) + " points tracked, " +
                std::to_string(needed) + " needed");
  }
  std::vector<cv::Point2f> from = pick(desired_points_, tracked);
  std::vector<cv::Point2f> to(tracked.size());
  std::transform(tracked.begin(), tracked.end(), to.begin(), [&tracks](std::size_t k) { return tracks[k].position; });
  std::vector<unsigned char> inlier_mask;
  const cv::Mat fitted = cv::findHomography(from, to, cv::RANSAC, parameters_.ransac_threshold_px, inlier_mask,
                                            kRansacIterations, kRansacConfidence);
  if (fitted.empty()) return lose("no homography fits the tracked points");
  cv::Matx33d homography(fitted);
  std::vector<bool> inlier(n, false);
  std::size_t inliers = 0;
  for (std::size_t i = 0; i < tracked.size(); ++i) {
    if (inlier_mask[i] != 0) {
      inlier[tracked[i]] = true;
      ++inliers;
    }
  }
  if (inliers < needed) {
    return lose(std::to_string(inliers) + " of " + std::to_string(n) + " points agree with a homography, " +
                std::to_string(needed) + " needed");
  }

  PointSetFrame frame;
  frame.state = PointSetState::tracking;
  frame.matched = matching;
  frame.inliers = static_cast<int>(inliers);
  frame.pixels.resize(n);
  frame.origins.assign(n, PointOrigin::predicted);
  frame.quality.assign(n, 0.0F);
  std::vector<std::size_t> rest;
  for (std::size_t k = 0; k < n; ++k) {
    if (inlier[k]) {
      frame.pixels[k] = tracks[k].position;
      frame.origins[k] = PointOrigin::tracked;
      frame.quality[k] = tracks[k].quality;
    } else {
      rest.push_back(k);
    }
  }
  // Re-acquisition: the lost and the outliers, from the prediction of the others' homography.
  if (!rest.empty()) {
    std::vector<PointTrack> again(n);
    track_from_prediction(image, homography, rest, again);
    const std::vector<cv::Point2f> predicted = predict(homography);
    for (const std::size_t k : rest) {
      const bool near = cv::norm(again[k].position - predicted[k]) <= parameters_.ransac_threshold_px;
      if (again[k].status == TrackStatus::tracked && near && again[k].residual_grey <= residual_limit) {
        frame.pixels[k] = again[k].position;
        frame.origins[k] = PointOrigin::reacquired;
        frame.quality[k] = again[k].quality;
      }
    }
  }
  // The least-squares homography of every measured point: the next image's prediction, and this
  // one's for the points not found.
  std::vector<std::size_t> measured;
  for (std::size_t k = 0; k < n; ++k) {
    if (frame.origins[k] != PointOrigin::predicted) measured.push_back(k);
  }
  std::vector<cv::Point2f> measured_pixels = pick(frame.pixels, measured);
  const cv::Mat refined = cv::findHomography(pick(desired_points_, measured), measured_pixels, 0);
  if (!refined.empty()) homography = cv::Matx33d(refined);
  const std::vector<cv::Point2f> predicted = predict(homography);
  for (std::size_t k = 0; k < n; ++k) {
    if (frame.origins[k] == PointOrigin::predicted) frame.pixels[k] = predicted[k];
  }
  frame.homography = homography;
  homography_ = homography;
  if (parameters_.templates == TemplateSource::previous_image) image.copyTo(previous_image_);
  previous_pixels_ = frame.pixels;
  previous_measured_.assign(n, false);
  for (const std::size_t k : measured) previous_measured_[k] = true;
  return frame;
}

}  // namespace vservo::points
