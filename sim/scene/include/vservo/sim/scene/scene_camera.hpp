// The simulated image source of a known 3D object (paper §3): the textured model rendered exactly
// over the cluttered background from a camera pose, with sensor noise, as frames for the host's
// pipeline (the model-based tracker's pose measurement). Each frame carries the ground truth: the
// pose, and the visible fraction of the object (1 − its occluded fraction; 0 when out of view).
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "vservo/sim/scene/clutter_background.hpp"
#include "vservo/sim/scene/lighting.hpp"
#include "vservo/sim/scene/model_appearance.hpp"
#include "vservo/sim/scene/model_renderer.hpp"
#include "vservo/sim/scene/object_catalogue.hpp"
#include "vservo/source/image_source.hpp"

namespace vservo::sim::scene {

struct SceneCameraOptions {
  SceneObject object = SceneObject::box;
  PinholeCamera camera;
  std::uint64_t seed = 1;    // of the object's texture, the background and the noise
  double noise_sigma = 2.0;  // grey levels
};

class SceneCamera final : public source::ImageSource {
 public:
  // `pose`: cMo of the next image, asked once per next() (may be empty when only frame_at is used).
  SceneCamera(const SceneCameraOptions& options, std::function<Pose<double>()> pose);
  SceneCamera(const SceneCamera&) = delete;
  SceneCamera& operator=(const SceneCamera&) = delete;
  ~SceneCamera() override = default;

  bool next(source::Frame& frame) override;
  std::string description() const override { return "the simulated camera (" + scene_object_name(options_.object) + ")"; }

  // Image k (its own noise) at cMo, optionally behind an occluder and under a lighting.
  source::Frame frame_at(const Pose<double>& cMo, int k, const Occluder* occluder = nullptr,
                         const Lighting& lighting = Lighting{}) const;
  const ObjectModel& model() const { return model_; }

 private:
  SceneCameraOptions options_;
  std::function<Pose<double>()> pose_;
  ObjectModel model_;
  ModelAppearance appearance_;
  ModelRenderer renderer_;
  ClutterBackground background_;
  int taken_ = 0;
};

}  // namespace vservo::sim::scene
