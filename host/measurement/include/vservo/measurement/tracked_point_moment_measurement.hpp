// Discrete moments of points tracked in the images (paper §2.3): the points are chosen once in
// the desired image by a corner detector (Harris or Shi–Tomasi), found in the first image by
// descriptor matching and followed by the point-set tracker (host/points: SSD or KLT), which keeps
// the same set in the same order, predicts a hidden point by the set's homography and re-acquires
// it when it shows again. The moments are those of the whole set in the normalised coordinates of
// this measurement's camera model.
//
// Valid while the tracker keeps the set (state tracking): every point has a position, measured or,
// for the few hidden ones, predicted by the homography of the measured majority — a planar
// object's points all obey it, so the moments stay those of the same object, and the servo goes
// on through a partial occlusion as the paper's §2.2.2 does through one. A set the tracker loses
// (too few inliers, not found by matching) is an invalid observation: tracking lost on the bus.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "vservo/host/camera_intrinsics.hpp"
#include "vservo/measurement/measurement.hpp"
#include "vservo/measurement/tracked_point_settings.hpp"
#include "vservo/points/point_set_frame.hpp"
#include "vservo/points/point_set_tracker.hpp"

namespace vservo::measurement {

struct TrackedPointMomentCreation;

class TrackedPointMomentMeasurement final : public Measurement {
  struct Key {};  // only create() and like() construct one (through std::make_unique)

 public:
  // Detects the points in `desired_image` and keeps them with the image for matching. Refuses (an
  // error sentence) an empty image, invalid settings, or fewer corners than settings.min_points.
  static TrackedPointMomentCreation create(const cv::Mat1b& desired_image, const CameraIntrinsics& camera,
                                           const TrackedPointSettings& settings);
  // The same desired image and points as `other`, with a tracker of its own that has seen nothing
  // yet: the servo's measurement and the one teaching the reference share their points.
  static std::unique_ptr<TrackedPointMomentMeasurement> like(const TrackedPointMomentMeasurement& other);

  // Observation.sites: the points measured in this image (tracked or re-acquired);
  // inlier_ratio: their fraction of the set; residual_px: 0.
  Observation measure(const source::Frame& frame) override;
  ObservationKind kind() const override { return ObservationKind::moments; }
  std::string description() const override;

  std::size_t point_count() const { return tracker_.desired_points().size(); }
  const std::vector<cv::Point2f>& desired_points() const { return tracker_.desired_points(); }
  const points::PointSetFrame& last_frame() const { return last_; }

  TrackedPointMomentMeasurement(Key key, points::PointSetTracker tracker, cv::Mat1b desired_image,
                                const CameraIntrinsics& camera);

 private:

  points::PointSetTracker tracker_;
  cv::Mat1b desired_image_;
  CameraIntrinsics camera_;
  points::PointSetFrame last_;
};

struct TrackedPointMomentCreation {
  std::unique_ptr<TrackedPointMomentMeasurement> measurement;
  std::string error;  // set when there is no measurement
};

}  // namespace vservo::measurement
