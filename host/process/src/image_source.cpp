#include "vservo/process/image_source.hpp"

#include <cstdlib>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace vservo::process {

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

VideoSource::VideoSource(ImageSourceKind kind, const std::string& path) {
  switch (kind) {
    case ImageSourceKind::images:
      // CAP_IMAGES reads a printf pattern (seq/image%04d.png) until the first missing index.
      capture_.open(path, cv::CAP_IMAGES);
      description_ = "images " + path;
      break;
    case ImageSourceKind::video:
      capture_.open(path, cv::CAP_ANY);
      description_ = "video " + path;
      break;
    case ImageSourceKind::camera:
      capture_.open(device_index(path), cv::CAP_ANY);
      description_ = "camera " + path;
      break;
    case ImageSourceKind::simulated: throw std::runtime_error("VideoSource: the simulated camera is not a video");
  }
  if (!capture_.isOpened()) throw std::runtime_error("cannot open " + description_);
}

bool VideoSource::next(cv::Mat1b& gray) {
  cv::Mat frame;
  if (!capture_.read(frame) || frame.empty()) return false;
  if (frame.channels() == 1) {
    frame.convertTo(gray, CV_8U);
  } else {
    cv::cvtColor(frame, gray, cv::COLOR_BGR2GRAY);
  }
  return true;
}

}  // namespace vservo::process
