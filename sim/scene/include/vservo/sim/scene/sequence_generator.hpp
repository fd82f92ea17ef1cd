// A synthetic tracking sequence: the textured object moving along its trajectory over
// the cluttered background, with an occlusion phase (a board slides in until it covers 30 % of the
// object's projected area, holds, and leaves), a lighting change phase, and Gaussian image noise.
// Frames are rendered on demand and depend only on the options (the same seed gives the same bytes).
#pragma once

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "vservo/common/se3.hpp"
#include "vservo/sim/scene/clutter_background.hpp"
#include "vservo/sim/scene/lighting.hpp"
#include "vservo/sim/scene/model_appearance.hpp"
#include "vservo/sim/scene/model_renderer.hpp"
#include "vservo/sim/scene/object_catalogue.hpp"
#include "vservo/sim/scene/occluder.hpp"

namespace vservo::sim::scene {

struct SequenceOptions {
  SceneObject object = SceneObject::box;
  int frames = 150;
  std::uint64_t seed = 1;
  int width = 640;
  int height = 480;
  double noise_sigma = 2.0;  // grey levels
  bool occlusion = true;
  bool lighting = true;
  // Fast motion: frame k shows the trajectory at t = speed · k / 30 s.
  double speed = 1.0;
  // Motion blur: each frame averages this many renderings spread evenly over the exposure, half
  // a frame interval centred on the frame's time (the ground truth is the pose at the centre).
  int blur_samples = 1;
  // rich_texture_appearance instead of random_appearance.
  bool rich_texture = false;
};

// The phases, as frame ranges [first, last): occlusion over 25–55 % of the sequence (coverage
// ramps 0 → 30 % in the first 30 % of it, holds, ramps back in the last 30 %), lighting change over
// 60–90 %.
struct SequencePhases {
  int occlusion_first = 0, occlusion_last = 0;
  int lighting_first = 0, lighting_last = 0;
  // The occluded fraction aimed at in frame k (0 outside the occlusion phase).
  double occlusion_target(int k) const;
  bool in_occlusion_hold(int k) const;
};
SequencePhases sequence_phases(int frames);

struct SequenceFrame {
  cv::Mat1b image;
  Pose<double> cMo;
  double occluded_fraction = 0.0;  // of the object's projected area, covered by the occluder
  RenderResult render;             // the noise-free rendering and its statistics
};

class SequenceGenerator {
 public:
  explicit SequenceGenerator(const SequenceOptions& options);
  // Its occluders point at its own texture: not copyable, not movable.
  SequenceGenerator(const SequenceGenerator&) = delete;
  SequenceGenerator& operator=(const SequenceGenerator&) = delete;
  ~SequenceGenerator() = default;

  const SequenceOptions& options() const { return options_; }
  const ObjectModel& model() const { return model_; }
  const PinholeCamera& camera() const { return renderer_.camera(); }
  const SequencePhases& phases() const { return phases_; }

  Pose<double> pose(int k) const;
  Lighting lighting(int k) const;
  // The occluder of frame k, or none when it is out of the picture.
  const Occluder* occluder(int k) const;
  SequenceFrame render(int k) const;

 private:
  void plan_occluder();
  double leading_edge_for_coverage(const std::vector<cv::Point>& silhouette, double coverage) const;
  RenderResult render_at(double t, const Occluder* occluder) const;
  RenderResult exposure(int k) const;

  SequenceOptions options_;
  ObjectModel model_;
  ModelAppearance appearance_;
  ModelRenderer renderer_;
  ClutterBackground background_;
  Texture occluder_texture_;
  SequencePhases phases_;
  std::vector<Occluder> occluders_;  // one per frame
  std::vector<bool> occluder_shown_;
};

}  // namespace vservo::sim::scene
