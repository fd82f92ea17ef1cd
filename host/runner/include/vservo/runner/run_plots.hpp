// The pictures of a run, like the paper's Figure 1: the desired and initial images (a, b), the
// feature errors s − s* (c), the camera velocity (d) and, when the camera's true pose is known (a
// simulation), its 3D trajectory (e).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "vservo/runner/run_log.hpp"

namespace vservo::runner {

struct RunPictures {
  std::string title;   // the run's name, in the feature-error plot's title
  FeatureNames names;  // of the six features
  cv::Mat desired_image;
  cv::Mat initial_image;
  cv::Mat final_image;
  // For the trajectory: the object's outlines (object frame, metres) and the desired camera pose.
  std::vector<std::vector<Eigen::Vector3d>> object_outlines;
  std::optional<Pose<double>> desired_cMo;
};

// Writes feature_errors.png (when the errors are known), camera_velocity.png, trajectory.png (when
// the poses are known) and the images desired.png, initial.png, final.png (those given) into
// `dir`; returns the paths written. Throws std::runtime_error naming the file it could not write.
std::vector<std::string> write_run_plots(const std::vector<IterationRecord>& records, const RunPictures& pictures,
                                         const std::string& dir);

}  // namespace vservo::runner
