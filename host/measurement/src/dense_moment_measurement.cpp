#include "vservo/measurement/dense_moment_measurement.hpp"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "vservo/host/graded_moments.hpp"
#include "vservo/host/image_moments.hpp"

namespace vservo::measurement {

namespace {

// With lens distortion the image is remapped onto the distortion-free pinhole before measuring
// (as image_dense_moments does for binary moments).
cv::Mat undistorted(const cv::Mat1b& image, const CameraIntrinsics& camera) {
  if (!camera.has_distortion()) return image;
  cv::Mat out;
  cv::undistort(image, out, cv::Mat(camera.camera_matrix()), cv::Mat(camera.distortion));
  return out;
}

}  // namespace

DenseMomentMeasurement::DenseMomentMeasurement(const CameraIntrinsics& camera, const BinarizationSettings& binarization)
    : camera_(camera), binarization_(binarization), engine_(camera) {}

std::string DenseMomentMeasurement::description() const {
  return std::string("dense moments (") + (binarization_.graded ? "graded" : "binary") + ", " +
         (binarization_.dark_object ? "dark" : "bright") + " object)";
}

Observation DenseMomentMeasurement::measure(const source::Frame& frame) {
  if (frame.image.empty()) return Observation{};
  return measure_image(frame.image);
}

Observation DenseMomentMeasurement::measure_image(const cv::Mat1b& image) const {
  Observation o;
  o.kind = ObservationKind::moments;
  const ObjectPolarity polarity = binarization_.dark_object ? ObjectPolarity::dark : ObjectPolarity::bright;
  if (binarization_.graded) {
    const GradedBinarization graded = graded_binarization(image, polarity);
    o.threshold = graded.low;
    o.moments = graded_dense_moments(engine_, undistorted(image, camera_), graded);
  } else {
    Binarization binarization;
    binarization.threshold = binarization_.otsu ? otsu_threshold(image) : binarization_.threshold;
    binarization.polarity = polarity;
    o.threshold = binarization.threshold;
    o.moments = camera_.has_distortion() ? image_dense_moments(image, camera_, binarization)
                                         : engine_.compute(image, binarization);
  }
  o.valid = o.moments(0, 0) > 0.0;
  return o;
}

}  // namespace vservo::measurement
