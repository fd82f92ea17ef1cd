// Discrete moments of the object's tracked points (paper §2.3), in the normalised coordinates of
// this measurement's camera model. The points come with the frame, in the order of the desired
// set, from whatever tracks them (a point tracker in images, or the simulation's projection).
#pragma once

#include <cstddef>

#include "vservo/host/camera_intrinsics.hpp"
#include "vservo/measurement/measurement.hpp"

namespace vservo::measurement {

class PointMomentMeasurement final : public Measurement {
 public:
  // `point_count`: the size of the desired set.
  PointMomentMeasurement(const CameraIntrinsics& camera, std::size_t point_count);

  // Valid only when every point of the set is there: discrete moments of a subset are the moments
  // of another object, so a lost point is a lost measurement.
  Observation measure(const source::Frame& frame) override;
  ObservationKind kind() const override { return ObservationKind::moments; }
  std::string description() const override;

 private:
  CameraIntrinsics camera_;
  std::size_t point_count_;
};

}  // namespace vservo::measurement
