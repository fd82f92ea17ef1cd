// The homography from a desired image of a planar object to a new image by descriptor matching:
// ORB keypoints and binary descriptors (Rublee et al. 2011), the two nearest neighbours by Hamming
// distance with Lowe's ratio test, and cv::findHomography with RANSAC. The desired image's
// features are computed once.
#pragma once

#include <optional>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>

namespace vservo::points {

struct PlanarMatch {
  std::optional<cv::Matx33d> homography;  // desired → image, when enough matches agree
  int matches = 0;                        // after the ratio test
  int inliers = 0;                        // of RANSAC
};

class PlanarMatcher {
 public:
  PlanarMatcher(const cv::Mat1b& desired, int features, double ratio, double ransac_threshold_px, int min_inliers);

  PlanarMatch match(const cv::Mat1b& image) const;
  int desired_keypoints() const { return static_cast<int>(desired_keypoints_.size()); }

 private:
  cv::Ptr<cv::ORB> orb_;
  std::vector<cv::KeyPoint> desired_keypoints_;
  cv::Mat desired_descriptors_;
  double ratio_;
  double ransac_threshold_px_;
  int min_inliers_;
};

}  // namespace vservo::points
