// Dense moments of a planar object's region (paper §2): the image binarised (graded sub-pixel
// weights or a threshold), undistorted when the camera model has lens distortion, and its moments
// up to order 6 in the normalised coordinates of this measurement's camera model — which may be
// wrong, as in paper §2.2.2: a desired image taken with the same model still means s = s* there.
#pragma once

#include "vservo/host/camera_intrinsics.hpp"
#include "vservo/host/dense_moments.hpp"
#include "vservo/measurement/binarization_settings.hpp"
#include "vservo/measurement/measurement.hpp"

namespace vservo::measurement {

class DenseMomentMeasurement final : public Measurement {
 public:
  DenseMomentMeasurement(const CameraIntrinsics& camera, const BinarizationSettings& binarization);

  // Valid when any object pixel is found (a real image says nothing of what is outside it).
  Observation measure(const source::Frame& frame) override;
  ObservationKind kind() const override { return ObservationKind::moments; }
  std::string description() const override;

  Observation measure_image(const cv::Mat1b& image) const;

 private:
  CameraIntrinsics camera_;
  BinarizationSettings binarization_;
  DenseMomentEngine engine_;
};

}  // namespace vservo::measurement
