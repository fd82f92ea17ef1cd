#include "vservo/source/video_source.hpp"

#include <cstdlib>
#include <stdexcept>

#include <fstream>

#include <opencv2/imgcodecs.hpp>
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

ImageSequencePattern sequence_pattern(const std::string& text) {
  ImageSequencePatternResult parsed = ImageSequencePattern::parse(text);
  if (!parsed.pattern) throw std::runtime_error(parsed.error);
  return *parsed.pattern;
}

bool file_exists(const std::string& path) { return static_cast<bool>(std::ifstream(path)); }

}  // namespace

VideoSource::VideoSource(VideoKind kind, const std::string& path) {
  switch (kind) {
    case VideoKind::images:
      pattern_ = sequence_pattern(path);
      description_ = "images " + path;
      if (const std::optional<std::size_t> first = pattern_->first_index()) {
        next_file_ = *first;
        return;
      }
      throw std::runtime_error("cannot open " + description_ + ": no file " + pattern_->path(0) + " or " +
                               pattern_->path(1));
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

bool VideoSource::read(cv::Mat& image) {
  if (!pattern_) return capture_.read(image) && !image.empty();
  // The first missing index ends the sequence; a file there that is not an image is an error.
  const std::string path = pattern_->path(next_file_);
  if (!file_exists(path)) return false;
  image = cv::imread(path, cv::IMREAD_COLOR);
  if (image.empty()) throw std::runtime_error(path + ": cannot read the image");
  ++next_file_;
  return true;
}

bool VideoSource::next(Frame& frame) {
  cv::Mat image;
  if (!read(image)) return false;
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
