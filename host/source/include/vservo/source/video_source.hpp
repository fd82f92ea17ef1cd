// Real images through OpenCV's VideoCapture: an image sequence (a printf pattern read until the
// first missing index), a video file, or a camera device; every frame converted to 8-bit grey.
#pragma once

#include <cstdint>
#include <string>

#include <opencv2/videoio.hpp>

#include "vservo/source/image_source.hpp"

namespace vservo::source {

enum class VideoKind : std::uint8_t { images, video, camera };

class VideoSource final : public ImageSource {
 public:
  // `path`: the pattern (images), the file (video) or the device index 0..63 (camera). Throws
  // std::runtime_error naming the source when it cannot be opened.
  VideoSource(VideoKind kind, const std::string& path);

  bool next(Frame& frame) override;
  std::string description() const override { return description_; }

 private:
  cv::VideoCapture capture_;
  std::string description_;
  int count_ = 0;
};

}  // namespace vservo::source
