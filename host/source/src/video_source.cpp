#include "vservo/source/video_source.hpp"

#include <cstdlib>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace vservo::source {

namespace {

int device_index(const std::string& path) {
  char* end = nullptr;
  const long index = std::strtol(path.c_str(), &end, 10);
  if (end == path.c_str() || *end != '\0' || index < 0 || index > 63) {
    throw std::runtime_error("camera: expected a device index 0..63, got '" + path + "'");
  }
  return static_cast<int>(index);
}

}  // namespace

VideoSource::VideoSource(VideoKind kind, const std::string& path) {
  switch (kind) {
    case VideoKind::images:
      capture_.open(path, cv::CAP_IMAGES);
      description_ = "images " + path;
      break;
    case VideoKind::video:
      capture_.open(path, cv::CAP_ANY);
      description_ = "video " + path;
      break;
    case VideoKind::camera:
      capture_.open(device_index(path), cv::CAP_ANY);
      description_ = "camera " + path;
      break;
  }
  if (!capture_.isOpened()) throw std::runtime_error("cannot open " + description_);
}

bool VideoSource::next(Frame& frame) {
  cv::Mat image;
  if (!capture_.read(image) || image.empty()) return false;
  frame = Frame{};
  frame.index = count_++;
  if (image.channels() == 1) {
    image.convertTo(frame.image, CV_8U);
  } else {
    cv::cvtColor(image, frame.image, cv::COLOR_BGR2GRAY);
  }
  return true;
}

}  // namespace vservo::source
