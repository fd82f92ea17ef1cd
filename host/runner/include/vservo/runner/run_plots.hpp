// The pictures of a run, like the paper's Figure 1: the desired and initial images (a, b), the
// feature errors s − s* (c), the camera velocity (d) and, when the camera's true pose is known (a
// simulation), its 3D trajectory (e) and, as in the paper's Figure 5 a–b, the object's pose cMo
// over the run against the desired one.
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

// Writes into `dir`, and returns the paths written in this order:
//   feature_errors.png    s − s* (when the errors are known in every record);
//   camera_velocity.png   the commanded twist, v in cm/s over ω in deg/s;
//   when the poses are known in every record (truth_known):
//     trajectory.png        the camera's path in the object frame;
//     pose_translation.png  the translation of cMo, x y z in cm;
//     pose_rotation.png     θu of cMo in degrees;
//   (both with desired_cMo's values dashed when it is set);
//   desired.png, initial.png, final.png  the images given.
// Nothing for no record. Throws std::runtime_error naming the file it could not write.
std::vector<std::string> write_run_plots(const std::vector<IterationRecord>& records, const RunPictures& pictures,
                                         const std::string& dir);

}  // namespace vservo::runner
