#include "vservo/points/predicted_view.hpp"

#include <cmath>

#include <opencv2/imgproc.hpp>

namespace vservo::points {

PredictedView predict_view(const cv::Mat1b& desired, const cv::Matx33d& desired_to_current,
                           const std::vector<cv::Point2f>& predicted, int margin, const cv::Size& image_size) {
  PredictedView result;
  std::vector<cv::Point2f> finite;
  for (const cv::Point2f& p : predicted) {
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::abs(p.x) < 1e6F && std::abs(p.y) < 1e6F) finite.push_back(p);
  }
  if (finite.empty() || desired.empty()) return result;
  const cv::Rect box = cv::boundingRect(finite);
  result.region = cv::Rect(box.x - margin, box.y - margin, box.width + 2 * margin, box.height + 2 * margin) &
                  cv::Rect(cv::Point(0, 0), image_size);
  if (result.region.empty()) return result;
  // dst(x) = desired(H⁻¹ T⁻¹ x) with T the shift to the region's corner.
  const cv::Matx33d to_region(1.0, 0.0, -result.region.x, 0.0, 1.0, -result.region.y, 0.0, 0.0, 1.0);
  cv::warpPerspective(desired, result.view, to_region * desired_to_current, result.region.size(), cv::INTER_LINEAR,
                      cv::BORDER_REPLICATE);
  return result;
}

}  // namespace vservo::points
