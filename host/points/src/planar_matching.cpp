#include "vservo/points/planar_matching.hpp"

#include <opencv2/calib3d.hpp>

namespace vservo::points {

PlanarMatcher::PlanarMatcher(const cv::Mat1b& desired, int features, double ratio, double ransac_threshold_px,
                             int min_inliers)
    : orb_(cv::ORB::create(features)),
      ratio_(ratio),
      ransac_threshold_px_(ransac_threshold_px),
      min_inliers_(min_inliers) {
  if (!desired.empty()) orb_->detectAndCompute(desired, cv::noArray(), desired_keypoints_, desired_descriptors_);
}

PlanarMatch PlanarMatcher::match(const cv::Mat1b& image) const {
  PlanarMatch result;
  if (image.empty() || desired_descriptors_.empty()) return result;
  std::vector<cv::KeyPoint> keypoints;
  cv::Mat descriptors;
  orb_->detectAndCompute(image, cv::noArray(), keypoints, descriptors);
  if (descriptors.rows < 2) return result;
  const cv::BFMatcher matcher(cv::NORM_HAMMING);
  std::vector<std::vector<cv::DMatch>> nearest;
  matcher.knnMatch(desired_descriptors_, descriptors, nearest, 2);
  std::vector<cv::Point2f> from;
  std::vector<cv::Point2f> to;
  for (const std::vector<cv::DMatch>& pair : nearest) {
    if (pair.size() < 2 || !(pair[0].distance < ratio_ * pair[1].distance)) continue;
    from.push_back(desired_keypoints_[static_cast<std::size_t>(pair[0].queryIdx)].pt);
    to.push_back(keypoints[static_cast<std::size_t>(pair[0].trainIdx)].pt);
  }
  result.matches = static_cast<int>(from.size());
  if (result.matches < min_inliers_) return result;
  std::vector<unsigned char> inlier;
  const cv::Mat h = cv::findHomography(from, to, cv::RANSAC, ransac_threshold_px_, inlier, 2000, 0.995);
  if (h.empty()) return result;
  result.inliers = cv::countNonZero(inlier);
  if (result.inliers >= min_inliers_) result.homography = cv::Matx33d(h);
  return result;
}

}  // namespace vservo::points
