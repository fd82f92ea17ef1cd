#include "vservo/measurement/tracked_point_moment_measurement.hpp"

#include <utility>

#include "vservo/host/image_moments.hpp"
#include "vservo/points/corner_detection.hpp"

namespace vservo::measurement {

TrackedPointMomentMeasurement::TrackedPointMomentMeasurement(Key /*key*/, points::PointSetTracker tracker,
                                                             cv::Mat1b desired_image, const CameraIntrinsics& camera)
    : tracker_(std::move(tracker)), desired_image_(std::move(desired_image)), camera_(camera) {}

TrackedPointMomentCreation TrackedPointMomentMeasurement::create(const cv::Mat1b& desired_image,
                                                                 const CameraIntrinsics& camera,
                                                                 const TrackedPointSettings& settings) {
  TrackedPointMomentCreation c;
  if (desired_image.empty()) {
    c.error = "the desired image is empty";
    return c;
  }
  const points::CornerDetection corners = points::detect_corners(desired_image, settings.detection);
  if (corners.error) {
    c.error = corners.error->message;
    return c;
  }
  if (corners.corners.size() < static_cast<std::size_t>(settings.min_points)) {
    c.error = "the desired image gives " + std::to_string(corners.corners.size()) + " corners, fewer than min_points (" +
              std::to_string(settings.min_points) + "): a textured object, a lower quality_level or min_distance_px";
    return c;
  }
  points::PointSetTrackerCreation tracker =
      points::PointSetTracker::create(desired_image, corners.corners, settings.tracker);
  if (!tracker.tracker) {
    c.error = tracker.error ? tracker.error->message : "the point-set tracker refused the desired image";
    return c;
  }
  c.measurement =
      std::make_unique<TrackedPointMomentMeasurement>(Key{}, std::move(*tracker.tracker), desired_image.clone(), camera);
  return c;
}

std::unique_ptr<TrackedPointMomentMeasurement> TrackedPointMomentMeasurement::like(
    const TrackedPointMomentMeasurement& other) {
  points::PointSetTrackerCreation tracker =
      points::PointSetTracker::create(other.desired_image_, other.desired_points(), other.tracker_.parameters());
  // The same image, points and parameters `other` was created with: they were accepted then.
  if (!tracker.tracker) return nullptr;
  return std::make_unique<TrackedPointMomentMeasurement>(Key{}, std::move(*tracker.tracker), other.desired_image_,
                                                         other.camera_);
}

std::string TrackedPointMomentMeasurement::description() const {
  const bool ssd = tracker_.parameters().tracking.method == points::TrackingMethod::ssd;
  return "discrete moments of " + std::to_string(point_count()) + " points tracked by " + (ssd ? "SSD" : "KLT");
}

Observation TrackedPointMomentMeasurement::measure(const source::Frame& frame) {
  Observation o;
  o.kind = ObservationKind::moments;
  if (frame.image.empty()) return o;
  last_ = tracker_.track(frame.image);
  if (last_.state != points::PointSetState::tracking) return o;
  std::vector<cv::Point2d> pixels(last_.pixels.begin(), last_.pixels.end());
  o.moments = pixel_point_moments(pixels, camera_);
  o.valid = o.moments(0, 0) > 0.0;
  const std::size_t measured = last_.count(points::PointOrigin::tracked) + last_.count(points::PointOrigin::reacquired);
  o.sites = static_cast<int>(measured);
  o.inlier_ratio = static_cast<double>(measured) / static_cast<double>(point_count());
  return o;
}

}  // namespace vservo::measurement
