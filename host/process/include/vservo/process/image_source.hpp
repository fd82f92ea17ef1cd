// Where vs-tracker's images come from: the simulated camera of a scenario (rendered at the pose
// the controller's joint-state telemetry gives, issue 5), or OpenCV's VideoCapture for an image
// sequence, a video file or a camera device.
#pragma once

#include <memory>
#include <string>

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include "vservo/process/tracker_process_options.hpp"

namespace vservo::process {

// Real images, grey levels. Throws std::runtime_error when the source cannot be opened.
class VideoSource {
 public:
  VideoSource(ImageSourceKind kind, const std::string& path);
  // The next image as 8-bit grey; false at the end of the sequence or file.
  bool next(cv::Mat1b& gray);
  const std::string& description() const { return description_; }

 private:
  cv::VideoCapture capture_;
  std::string description_;
};

}  // namespace vservo::process
