#include "vservo/process/frame_display.hpp"

#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include <opencv2/highgui.hpp>
#include <opencv2/imgproc.hpp>

#include "vservo/host/moment_overlay.hpp"
#include "vservo/tracker/model_drawing.hpp"

namespace vservo::process {

double principal_axis(const MomentSet<double>& m) {
  const double m00 = m(0, 0);
  if (!(m00 > 0.0)) return 0.0;
  const double xg = m(1, 0) / m00;
  const double yg = m(0, 1) / m00;
  const double mu20 = m(2, 0) - m00 * xg * xg;
  const double mu02 = m(0, 2) - m00 * yg * yg;
  const double mu11 = m(1, 1) - m00 * xg * yg;
  return 0.5 * std::atan2(2.0 * mu11, mu20 - mu02);
}

FrameDisplay::FrameDisplay(bool window, std::string video, double fps, const CameraIntrinsics& camera,
                           const measurement::Observation& desired)
    : window_(window), video_path_(std::move(video)), fps_(fps), camera_(camera), desired_(desired) {
  if (window_ && std::getenv("DISPLAY") == nullptr) throw std::runtime_error("--display needs a DISPLAY");
}

void FrameDisplay::show(const source::Frame& frame, const measurement::Observation& current,
                        const measurement::ModelPoseMeasurement* model) {
  if (!active() || frame.image.empty()) return;
  if (model != nullptr) {
    cv::Mat colour;
    cv::cvtColor(frame.image, colour, cv::COLOR_GRAY2BGR);
    tracker::draw_model(colour, model->tracker(), cv::Scalar(0, 255, 0), false);
    emit(colour);
    return;
  }
  const MomentDrawing now{current.moments, principal_axis(current.moments), {}};
  const MomentDrawing goal{desired_.moments, principal_axis(desired_.moments), {}};
  emit(draw_moment_overlay(frame.image, camera_, now, &goal));
}

void FrameDisplay::emit(const cv::Mat& picture) {
  if (!video_path_.empty()) {
    if (!recorder_.isOpened()) {
      recorder_.open(video_path_, cv::VideoWriter::fourcc('m', 'p', '4', 'v'), fps_, picture.size());
      if (!recorder_.isOpened()) throw std::runtime_error(video_path_ + ": cannot write the video");
    }
    recorder_.write(picture);
  }
  if (window_) {
    cv::imshow("vs-tracker", picture);
    cv::waitKey(1);
  }
}

}  // namespace vservo::process
