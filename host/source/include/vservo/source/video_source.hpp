// Real images: an image sequence (files named by an ImageSequencePattern, read from index 0 or 1
// until the first missing index), a video file or a camera device through OpenCV's VideoCapture;
// every frame converted to 8-bit grey.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include <opencv2/videoio.hpp>

#include "vservo/source/image_sequence_pattern.hpp"
#include "vservo/source/image_source.hpp"

namespace vservo::source {

enum class VideoKind : std::uint8_t { images, video, camera };

class VideoSource final : public ImageSource {
 public:
  // `path`: the pattern (images), the file (video) or the device index 0..63 (camera). Throws
  // std::runtime_error naming the source when it cannot be opened or the pattern is not one.
  VideoSource(VideoKind kind, const std::string& path);

  bool next(Frame& frame) override;
  std::string description() const override { return description_; }

 private:
  bool read(cv::Mat& image);

  std::optional<ImageSequencePattern> pattern_;  // images
  std::size_t next_file_ = 0;
  cv::VideoCapture capture_;  // video, camera
  std::string description_;
  int count_ = 0;
};

}  // namespace vservo::source
