// The simulated camera of a scenario, whatever it sees: the image source of the host's pipeline
// (next(): the frame at the pose the provider gives), and the frames and pictures at any pose that
// teaching the reference and drawing a run's pictures need. Implemented by SimulatedCamera (a
// planar object: dense images or tracked points) and SimulatedModelCamera (a 3D model).
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "vservo/common/se3.hpp"
#include "vservo/sil/scenario.hpp"
#include "vservo/source/image_source.hpp"

namespace vservo::sil {

// Where the camera is when the next image is taken: cMo.
using CameraPoseProvider = std::function<Pose<double>()>;

class ScenarioCamera : public source::ImageSource {
 public:
  // The frame at cMo for servo iteration k ≥ 0 (its lighting, occluders and noise); k < 0: desired
  // image number −1 − k, under the desired lighting.
  virtual source::Frame frame_at(const Pose<double>& cMo, int iteration) = 0;
  // The image alone at cMo for iteration k, for pictures (initial, desired, final), whatever is measured.
  virtual cv::Mat1b picture(const Pose<double>& cMo, int iteration) const = 0;
  // The object's outlines, object frame, metres: for the trajectory plot.
  virtual std::vector<std::vector<Eigen::Vector3d>> object_outlines() const = 0;
  // The size of the tracked point set (a points measurement), 0 otherwise.
  virtual std::size_t point_count() const { return 0; }
};

// The camera of `scenario` (kept by reference: it must outlive the camera).
std::unique_ptr<ScenarioCamera> scenario_camera(const Scenario& scenario, CameraPoseProvider pose);

// The images an operator takes at the desired pose c*Mo to teach the reference: desired image
// j = 0, 1, … of the camera, each with its own noise.
class DesiredImages final : public source::ImageSource {
 public:
  DesiredImages(ScenarioCamera& camera, const Pose<double>& cdMo) : camera_(&camera), cdMo_(cdMo) {}
  bool next(source::Frame& frame) override;
  std::string description() const override { return "the simulated camera at the desired pose"; }

 private:
  ScenarioCamera* camera_;
  Pose<double> cdMo_;
  int taken_ = 0;
};

}  // namespace vservo::sil
