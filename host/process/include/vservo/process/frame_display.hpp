// What vs-tracker shows and records of each image: the current moments' centre, equivalent ellipse
// and axis in green over the desired ones in blue, or the tracked model drawn in green; in a window
// (--display) and/or an MP4 file (--record).
#pragma once

#include <string>

#include <opencv2/videoio.hpp>

#include "vservo/host/camera_intrinsics.hpp"
#include "vservo/measurement/model_pose_measurement.hpp"
#include "vservo/measurement/observation.hpp"
#include "vservo/source/frame.hpp"

namespace vservo::process {

class FrameDisplay {
 public:
  // `window`: show a window (needs a DISPLAY: throws std::runtime_error without one); `video`: a
  // file to record into (empty: none); `fps`: its frame rate.
  FrameDisplay(bool window, std::string video, double fps, const CameraIntrinsics& camera,
               const measurement::Observation& desired);

  bool active() const { return window_ || !video_path_.empty(); }
  // `model`: the pose measurement, to draw its model (null for moments).
  void show(const source::Frame& frame, const measurement::Observation& current,
            const measurement::ModelPoseMeasurement* model);

 private:
  void emit(const cv::Mat& picture);

  bool window_;
  std::string video_path_;
  double fps_;
  CameraIntrinsics camera_;
  measurement::Observation desired_;
  cv::VideoWriter recorder_;
};

// The principal axis of the centred second moments (the orientation α before its π ambiguity is
// resolved): enough for the picture.
double principal_axis(const MomentSet<double>& moments);

}  // namespace vservo::process
