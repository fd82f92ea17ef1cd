#include "vservo/measurement/point_moment_measurement.hpp"

#include "vservo/host/image_moments.hpp"

namespace vservo::measurement {

PointMomentMeasurement::PointMomentMeasurement(const CameraIntrinsics& camera, std::size_t point_count)
    : camera_(camera), point_count_(point_count) {}

std::string PointMomentMeasurement::description() const {
  return "discrete moments of " + std::to_string(point_count_) + " points";
}

Observation PointMomentMeasurement::measure(const source::Frame& frame) {
  Observation o;
  o.kind = ObservationKind::moments;
  o.valid = !frame.points.empty() && frame.points.size() == point_count_;
  if (o.valid) o.moments = pixel_point_moments(frame.points, camera_);
  return o;
}

}  // namespace vservo::measurement
