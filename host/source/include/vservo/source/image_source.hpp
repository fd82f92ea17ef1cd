// Where the host's images come from (docs/architecture.md, "Host data flow"): a camera, a video,
// image files, or a simulated camera. The pipeline's measurements and run loop see only this.
#pragma once

#include <string>

#include "vservo/source/frame.hpp"

namespace vservo::source {

class ImageSource {
 public:
  virtual ~ImageSource() = default;
  ImageSource() = default;
  ImageSource(const ImageSource&) = delete;
  ImageSource& operator=(const ImageSource&) = delete;

  // The next frame; false at the end of the source (a sequence or a file has no more images).
  // Throws std::runtime_error when the source fails (a camera unplugged, an unreadable file).
  virtual bool next(Frame& frame) = 0;
  // What the images are, for log lines and the run's stop reason ("images seq/image%04d.png").
  virtual std::string description() const = 0;
};

}  // namespace vservo::source
