// Drawing of the tracked model over an image: the visible, unhidden parts of the model edges, the
// cylinders' limbs and the circles' rims, at the tracker's pose (optionally with its Moving Edge
// sites, inliers and outliers) or at any pose without tracking (ModelDrawing).
#pragma once

#include <vector>

#include <opencv2/core.hpp>

#include "vservo/common/se3.hpp"
#include "vservo/host/camera_intrinsics.hpp"
#include "vservo/tracker/cao_model.hpp"
#include "vservo/tracker/edge_tracker.hpp"
#include "vservo/tracker/tracker_parameters.hpp"

namespace vservo::tracker {

// image: 8-bit BGR of the camera's size, drawn in place.
void draw_model(cv::Mat& image, const EdgeTracker& tracker, const cv::Scalar& colour, bool with_sites);

// A model drawn at any pose with a camera, e.g. a measured and a desired pose over the same image
// (the paper's Figures 4–6). It draws what draw_model draws of a tracker at that pose, faces
// visible as on a tracker's first frame there (view angle below parameters.angle_appear_deg).
class ModelDrawing {
 public:
  // Throws TrackerParameterError for invalid parameters.
  ModelDrawing(const CaoModel& model, const CameraIntrinsics& camera, const TrackerParameters& parameters = {});

  // image: 8-bit BGR of the camera's size, drawn in place with lines `thickness_px` wide.
  void draw(cv::Mat& image, const Pose<double>& cMo, const cv::Scalar& colour, int thickness_px = 1);

 private:
  // Only for the visibility of its edges, limbs and rims at the pose given: it never tracks.
  EdgeTracker tracker_;
  std::vector<bool> face_visible_;
};

}  // namespace vservo::tracker
