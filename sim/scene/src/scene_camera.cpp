#include "vservo/sim/scene/scene_camera.hpp"

#include <stdexcept>

namespace vservo::sim::scene {

namespace {

// Independent streams of one seed (the texture, the background, each image's noise).
std::uint64_t sub_seed(std::uint64_t seed, std::uint64_t part) { return seed * 0x9E3779B97F4A7C15ULL + part; }

}  // namespace

SceneCamera::SceneCamera(const SceneCameraOptions& options, std::function<Pose<double>()> pose)
    : options_(options),
      pose_(std::move(pose)),
      model_(object_model(options.object)),
      appearance_(random_appearance(model_, sub_seed(options.seed, 1))),
      renderer_(options.camera),
      background_(cv::Size(options.camera.width, options.camera.height), sub_seed(options.seed, 2)) {}

bool SceneCamera::next(source::Frame& frame) {
  if (!pose_) throw std::logic_error("SceneCamera::next: no camera pose provider");
  frame = frame_at(pose_(), taken_);
  frame.index = taken_++;
  return true;
}

source::Frame SceneCamera::frame_at(const Pose<double>& cMo, int k, const Occluder* occluder,
                                    const Lighting& lighting) const {
  const cv::Mat1f background = background_.view(0.0, 0.0);
  SceneView view;
  view.model = &model_;
  view.appearance = &appearance_;
  view.cMo = cMo;
  view.occluder = occluder;
  view.background = &background;
  const RenderResult rendered = renderer_.render(view);
  cv::Mat1f lit = rendered.image.clone();
  apply_lighting(lit, lighting);
  if (options_.noise_sigma > 0.0) {
    cv::RNG rng(sub_seed(options_.seed, 100 + static_cast<std::uint64_t>(k)));
    cv::Mat1f noise(lit.size());
    rng.fill(noise, cv::RNG::NORMAL, 0.0, options_.noise_sigma);
    lit += noise;
  }
  source::Frame frame;
  frame.index = k;
  lit.convertTo(frame.image, CV_8U);  // rounds to nearest and saturates to [0, 255]
  frame.true_cMo = cMo;
  frame.visible_fraction = rendered.object_pixels > 0 ? 1.0 - rendered.occluded_fraction() : 0.0;
  return frame;
}

}  // namespace vservo::sim::scene
