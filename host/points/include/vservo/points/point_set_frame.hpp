// What the point-set tracker gives for one image: the desired set's points, always all of them and
// always in the desired order, each with where its position comes from, and whether the set as a
// whole is tracked.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace vservo::points {

enum class PointSetState : std::uint8_t { tracking, lost };

enum class PointOrigin : std::uint8_t {
  tracked,     // measured by the tracker and an inlier of the homography
  reacquired,  // lost or an outlier, found again by the tracker around its homography prediction
  predicted,   // not found in this image (occluded, out of view): the homography's prediction
  lost,        // the set is lost: no position this image
};

struct PointSetFrame {
  PointSetState state = PointSetState::lost;
  std::vector<cv::Point2f> pixels;    // same order and size as the desired points
  std::vector<PointOrigin> origins;   // per point
  std::vector<float> quality;         // per point: the tracker's, 0 for predicted and lost
  cv::Matx33d homography = cv::Matx33d::eye();  // desired image → this image (tracking only)
  int inliers = 0;      // tracked points consistent with the homography
  bool matched = false;  // this image was (re)initialised by descriptor matching
  std::string reason;   // why the set is lost, empty while tracking

  std::size_t count(PointOrigin origin) const;
  // Tracking with every point measured in this image (tracked or re-acquired, none predicted).
  bool all_measured() const;
};

}  // namespace vservo::points
