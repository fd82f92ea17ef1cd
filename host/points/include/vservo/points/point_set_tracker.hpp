// Tracks a fixed set of points of a planar object through images (paper §2.3: the discrete
// moments of a point set need the same points, in the same order, in every image):
//
// 1. The points are chosen in the desired image (detect_corners, or given).
// 2. In the first image (or after the set was lost) the object is found by ORB matching and a
//    RANSAC homography H (desired → image); each point starts at H p*.
// 3. Each image, every point is tracked (SSD or KLT) from its position in the previous frame —
//    in the desired image warped by the previous homography (the default), or in the previous image
//    — and RANSAC fits H to the tracked points.
// 4. A point the tracker lost, or an outlier of H, is predicted at H p* and re-acquired: tracked
//    from the desired image warped by H, starting at the prediction, and accepted within
//    ransac_threshold_px of it. One not found keeps the prediction, flagged `predicted`.
// 5. With fewer than max(min_inliers, ceil(min_inlier_fraction · N)) inliers the set is lost (the
//    next image matches again); a lost set gives no positions.
//
// A point is never dropped, added or reordered: the moments of the set are those of the same
// points, and `origins` says which of them this image measured.
#pragma once

#include <optional>
#include <vector>

#include <opencv2/core.hpp>

#include "vservo/points/parameter_error.hpp"
#include "vservo/points/planar_matching.hpp"
#include "vservo/points/point_set_frame.hpp"
#include "vservo/points/point_set_tracker_parameters.hpp"

namespace vservo::points {

struct PointSetTrackerCreation;

class PointSetTracker {
 public:
  // Refuses (an error naming the field) invalid parameters, an empty desired image, fewer than 4
  // desired points, or a desired point that is not finite or not inside the desired image.
  static PointSetTrackerCreation create(const cv::Mat1b& desired_image, const std::vector<cv::Point2f>& desired_points,
                                        const PointSetTrackerParameters& parameters);

  PointSetFrame track(const cv::Mat1b& image);
  // Forget the previous images: the next one is matched again.
  void reset();

  const std::vector<cv::Point2f>& desired_points() const { return desired_points_; }
  const PointSetTrackerParameters& parameters() const { return parameters_; }

 private:
  PointSetTracker(const cv::Mat1b& desired_image, std::vector<cv::Point2f> desired_points,
                  const PointSetTrackerParameters& parameters);

  std::vector<cv::Point2f> predict(const cv::Matx33d& homography) const;
  // Tracks `which` points from the desired image warped by `homography` into `image`.
  void track_from_prediction(const cv::Mat1b& image, const cv::Matx33d& homography,
                             const std::vector<std::size_t>& which, std::vector<PointTrack>& tracks) const;
  PointSetFrame lose(std::string reason);

  cv::Mat1b desired_image_;
  std::vector<cv::Point2f> desired_points_;
  PointSetTrackerParameters parameters_;
  PlanarMatcher matcher_;
  std::optional<cv::Matx33d> homography_;  // desired → previous image, while tracking
  cv::Mat1b previous_image_;
  std::vector<cv::Point2f> previous_pixels_;
  std::vector<bool> previous_measured_;
};

struct PointSetTrackerCreation {
  std::optional<PointSetTracker> tracker;
  std::optional<ParameterError> error;  // set when there is no tracker
};

}  // namespace vservo::points
