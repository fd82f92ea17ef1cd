// The desired image as a homography H (desired → current) says the current image shows it: the
// desired image warped by H (bilinear), over a region of the current image only. Tracking from it
// into the current image starts every point at its prediction H p*, with the desired appearance.
#pragma once

#include <vector>

#include <opencv2/core.hpp>

namespace vservo::points {

struct PredictedView {
  cv::Mat1b view;  // the warped desired image over `region`
  cv::Rect region;  // of the current image; empty when the prediction falls outside it
};

// `region` is the bounding box of `predicted` points grown by `margin` px, within `image_size`.
PredictedView predict_view(const cv::Mat1b& desired, const cv::Matx33d& desired_to_current,
                           const std::vector<cv::Point2f>& predicted, int margin, const cv::Size& image_size);

}  // namespace vservo::points
