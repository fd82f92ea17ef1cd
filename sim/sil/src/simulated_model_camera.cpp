#include "vservo/sil/simulated_model_camera.hpp"

#include <cmath>
#include <stdexcept>

namespace vservo::sil {

namespace {

sim::scene::SceneCameraOptions scene_options(const Scenario& s) {
  sim::scene::SceneCameraOptions o;
  o.object = s.model.object;
  o.camera = pinhole_camera(s.camera);
  o.seed = s.seed;
  o.noise_sigma = s.noise_sigma;
  return o;
}

// Desired image j is noise frame 2³⁰ + j of the scene camera: no servo image shares its noise.
int noise_frame(int iteration) { return iteration >= 0 ? iteration : (1 << 30) + (-1 - iteration); }

}  // namespace

sim::scene::PinholeCamera pinhole_camera(const CameraIntrinsics& c) {
  sim::scene::PinholeCamera p;
  p.px = c.px;
  p.py = c.py;
  p.u0 = c.u0;
  p.v0 = c.v0;
  p.width = c.width;
  p.height = c.height;
  return p;
}

SimulatedModelCamera::SimulatedModelCamera(const Scenario& scenario, CameraPoseProvider pose)
    : scenario_(&scenario),
      pose_(std::move(pose)),
      scene_(scene_options(scenario), {}),
      // Stream 3 of the seed: the scene camera's own are 1 (texture), 2 (clutter), 100 + k (noise).
      board_texture_(sim::scene::occluder_texture(scenario.seed * 0x9E3779B97F4A7C15ULL + 3U)) {}

bool SimulatedModelCamera::next(source::Frame& frame) {
  if (!pose_) throw std::logic_error("SimulatedModelCamera::next: no camera pose provider");
  frame = frame_at(pose_(), iteration_);
  frame.index = iteration_++;
  return true;
}

std::optional<sim::scene::Occluder> SimulatedModelCamera::board_at(int iteration) const {
  for (const BoardSpec& b : scenario_->boards) {
    if (iteration < b.from_iteration || iteration > b.to_iteration) continue;
    const double p = static_cast<double>(iteration - b.from_iteration) / (b.to_iteration - b.from_iteration);
    sim::scene::Occluder o;
    o.leading_u = b.start_u + p * (b.end_u - b.start_u);
    o.width = b.width;
    o.top_v = b.top_v;
    o.tilt = b.tilt_deg * M_PI / 180.0;
    o.depth = b.depth;
    o.texture = &board_texture_;
    return o;
  }
  return std::nullopt;
}

source::Frame SimulatedModelCamera::render(const Pose<double>& cMo, int iteration) const {
  const LightingPhase& phase = iteration < 0 ? scenario_->desired_lighting : scenario_->lighting_at(iteration);
  sim::scene::Lighting lighting;
  lighting.gain = phase.gain;
  lighting.offset = phase.offset;
  const std::optional<sim::scene::Occluder> board = iteration >= 0 ? board_at(iteration) : std::nullopt;
  return scene_.frame_at(cMo, noise_frame(iteration), board ? &*board : nullptr, lighting);
}

source::Frame SimulatedModelCamera::frame_at(const Pose<double>& cMo, int iteration) {
  source::Frame f = render(cMo, iteration);
  f.index = iteration;
  return f;
}

cv::Mat1b SimulatedModelCamera::picture(const Pose<double>& cMo, int iteration) const {
  return render(cMo, iteration).image;
}

std::vector<std::vector<Eigen::Vector3d>> SimulatedModelCamera::object_outlines() const {
  const sim::scene::ObjectModel& m = scene_.model();
  std::vector<std::vector<Eigen::Vector3d>> outlines;
  for (const sim::scene::ModelFace& face : m.faces) {
    std::vector<Eigen::Vector3d> loop;
    for (int index : face.points) loop.push_back(m.points[static_cast<std::size_t>(index)]);
    outlines.push_back(loop);
  }
  return outlines;
}

}  // namespace vservo::sil
