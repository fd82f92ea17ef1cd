// The simulated image source of a scenario: what the camera sees of the planar scene from a camera
// pose, as frames for the host's pipeline. For dense moments and tracked points it renders the image
// (lighting phase, occluders, the object's texture and sensor noise of the iteration); for the
// projected points (measurement points) it acts as a point tracker, the object's points projected
// with Gaussian tracking noise (paper §2.3), points outside the image lost. Each frame carries the ground truth a simulator knows (the pose, the visible fraction).
#pragma once

#include <random>
#include <string>
#include <vector>

#include "vservo/sil/scenario_camera.hpp"
#include "vservo/sim/planar/planar_renderer.hpp"
#include "vservo/sim/planar/planar_scene.hpp"

namespace vservo::sil {

class SimulatedCamera final : public ScenarioCamera {
 public:
  // `pose`: asked once per next(); may be empty when only frame_at() is used.
  SimulatedCamera(const Scenario& scenario, CameraPoseProvider pose);

  // The frame of servo iteration k ≥ 0 at the provider's pose (k counts the calls).
  bool next(source::Frame& frame) override;
  std::string description() const override;

  source::Frame frame_at(const Pose<double>& cMo, int iteration) override;
  cv::Mat1b picture(const Pose<double>& cMo, int iteration) const override { return render(cMo, iteration); }
  std::vector<std::vector<Eigen::Vector3d>> object_outlines() const override;
  std::size_t point_count() const override {
    return scenario_->measurement == MeasurementKind::points ? points_.size() : 0;
  }

  // The image at cMo for iteration k, and what of the object it shows.
  cv::Mat1b render(const Pose<double>& cMo, int iteration, sim::RenderStats* stats = nullptr) const;
  const sim::PlanarScene& scene() const { return scene_; }

 private:
  sim::PlanarScene scene_at(int iteration) const;
  std::vector<cv::Point2d> tracked_points(const Pose<double>& cMo, double& visible_fraction);

  const Scenario* scenario_;
  CameraPoseProvider pose_;
  sim::PlanarScene scene_;
  std::vector<Eigen::Vector2d> points_;  // object frame, the points measurement's set
  sim::PlanarRenderer renderer_;
  std::mt19937_64 rng_;
  int iteration_ = 0;
};

// The planar object a scenario describes (complex shape, rectangle, ellipse, polygon, bitmap).
sim::PlanarObject make_object(const ObjectSpec& spec, const std::string& scenario_file);
sim::SimCamera sim_camera(const CameraIntrinsics& camera);

}  // namespace vservo::sil
