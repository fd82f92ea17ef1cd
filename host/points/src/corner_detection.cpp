#include "vservo/points/corner_detection.hpp"

#include <utility>

#include <opencv2/imgproc.hpp>

namespace vservo::points {

CornerDetection detect_corners(const cv::Mat1b& image, const CornerDetectionParameters& parameters,
                               const cv::Mat1b& mask) {
  CornerDetection result;
  if (auto invalid = validate(parameters)) {
    result.error = std::move(invalid);
    return result;
  }
  if (image.empty()) {
    result.error = ParameterError{"image", "the image is empty"};
    return result;
  }
  if (!mask.empty() && mask.size() != image.size()) {
    result.error = ParameterError{"mask", "the mask must be empty or of the image's size"};
    return result;
  }
  cv::goodFeaturesToTrack(image, result.corners, parameters.max_corners, parameters.quality_level,
                          parameters.min_distance_px, mask, parameters.block_size,
                          parameters.response == CornerResponse::harris, parameters.harris_k);
  if (parameters.subpixel && !result.corners.empty()) {
    const int w = parameters.subpixel_half_window;
    cv::cornerSubPix(image, result.corners, cv::Size(w, w), cv::Size(-1, -1),
                     cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS,
                                      parameters.subpixel_max_iterations, parameters.subpixel_epsilon_px));
  }
  return result;
}

}  // namespace vservo::points
