// The tracked object over the images of a pose run, as in the paper's Figures 4–6: each image with
// the model at the measured pose in green and at the desired pose in blue, written to a video as
// the run goes (overlay.avi) and, at the end, a strip of thumbnails at telling moments
// (overlay_strip.png): the first image, those where the remaining displacement to the desired pose
// first drops to ½, ¼, ⅛ and 1/16 of the initial one, and the last image.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include "vservo/common/se3.hpp"
#include "vservo/host/camera_intrinsics.hpp"
#include "vservo/measurement/observation.hpp"
#include "vservo/runner/iteration_record.hpp"
#include "vservo/source/frame.hpp"
#include "vservo/tracker/cao_model.hpp"
#include "vservo/tracker/model_drawing.hpp"

namespace vservo::runner {

class PoseOverlay {
 public:
  static constexpr int kThumbnailWidth = 320;  // px; the height keeps the image's aspect
  static constexpr int kStripGap = 4;          // px of white between thumbnails
  static constexpr int kMilestones = 4;        // remaining displacement ½, ¼, ⅛, 1/16

  // `dir`: where overlay.avi and overlay_strip.png go (created if missing); `fps`: the video's rate.
  // The video is opened here, at the camera's size. Throws std::runtime_error naming the folder or
  // overlay.avi if either cannot be created, std::invalid_argument if fps ≤ 0.
  PoseOverlay(const tracker::CaoModel& model, const CameraIntrinsics& camera, const Pose<double>& desired_cMo,
              const std::string& dir, double fps = 25.0);

  // Fits RunLoop::FrameObserver: call for every frame. A frame without an image is skipped.
  // Throws std::runtime_error naming overlay.avi if the image is not of the camera's size.
  void observe(const source::Frame& frame, const measurement::Observation& observation, const IterationRecord& record);

  // Finishes the video and writes the strip; returns the paths written (none, and no video left,
  // without an image). Throws std::runtime_error naming the file it could not write.
  std::vector<std::string> finish();

  // The picture of one image, as the video shows it: the desired model in blue, then the measured
  // one in green over it, or a red "lost" label when the observation is invalid (tracking lost).
  cv::Mat3b picture(const cv::Mat1b& image, const measurement::Observation& observation);

 private:
  struct Thumbnail {
    int image = 0;  // the record's iteration
    cv::Mat3b pixels;
  };
  static Thumbnail thumbnail(const cv::Mat3b& picture, int image);
  // Remaining displacement to the desired pose relative to the first measured one: the larger of
  // the translation's and the rotation's ratios (those not already at the desired pose).
  double remaining(const Pose<double>& cMo) const;

  tracker::ModelDrawing drawing_;
  Pose<double> desired_cMo_;
  std::string video_path_;
  std::string strip_path_;
  double fps_;
  cv::VideoWriter video_;
  cv::Size video_size_;
  std::optional<Pose<double>> first_cMo_;  // the first valid measured pose
  std::optional<Thumbnail> first_;
  std::vector<Thumbnail> milestones_;  // at most kMilestones
  std::optional<Thumbnail> last_;
  bool finished_ = false;
};

}  // namespace vservo::runner
