// The simulated camera of a pose scenario (paper §3): the textured 3D model rendered exactly over
// clutter (sim/scene) at the camera's pose, under the lighting phase of the iteration, behind the
// boards passing in front of the camera, with sensor noise. Each frame carries the ground truth
// (the pose, the visible fraction of the object).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "vservo/sil/scenario_camera.hpp"
#include "vservo/sim/scene/object_catalogue.hpp"
#include "vservo/sim/scene/occluder.hpp"
#include "vservo/sim/scene/scene_camera.hpp"
#include "vservo/sim/scene/texture.hpp"

namespace vservo::sil {

class SimulatedModelCamera final : public ScenarioCamera {
 public:
  SimulatedModelCamera(const Scenario& scenario, CameraPoseProvider pose);

  bool next(source::Frame& frame) override;
  std::string description() const override { return scene_.description(); }
  source::Frame frame_at(const Pose<double>& cMo, int iteration) override;
  cv::Mat1b picture(const Pose<double>& cMo, int iteration) const override;
  std::vector<std::vector<Eigen::Vector3d>> object_outlines() const override;

  const sim::scene::ObjectModel& model() const { return scene_.model(); }
  // The board in front of the camera at iteration k, if any.
  std::optional<sim::scene::Occluder> board_at(int iteration) const;

 private:
  source::Frame render(const Pose<double>& cMo, int iteration) const;

  const Scenario* scenario_;
  CameraPoseProvider pose_;
  sim::scene::SceneCamera scene_;
  sim::scene::Texture board_texture_;
  int iteration_ = 0;
};

// The scene renderer's camera for a scenario's.
sim::scene::PinholeCamera pinhole_camera(const CameraIntrinsics& camera);

}  // namespace vservo::sil
