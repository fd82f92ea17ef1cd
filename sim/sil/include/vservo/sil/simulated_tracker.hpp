// The host's measurement side in the one-process simulation: it renders what the camera sees from
// the true camera pose, binarises the image and computes its dense moments in the normalised
// coordinates of the tracker's own camera model (which may be wrong, paper §2.2.2) — or projects
// the object's points and computes their discrete moments (paper §2.3) — exactly as the host
// process does with a real camera.
#pragma once

#include <memory>
#include <random>

#include <opencv2/core.hpp>

#include "vservo/common/moment_set.hpp"
#include "vservo/host/dense_moments.hpp"
#include "vservo/sil/scenario.hpp"
#include "vservo/sim/planar/planar_renderer.hpp"
#include "vservo/sim/planar/planar_scene.hpp"

namespace vservo::sil {

struct Measurement {
  MomentSet<double> moments{};
  bool visible = false;           // any object pixel or point in the image
  double visible_fraction = 0.0;  // of the object in the image
  int threshold = 0;
  cv::Mat1b image;                // the rendered image (dense; empty for points)
};

class SimulatedTracker {
 public:
  explicit SimulatedTracker(const Scenario& scenario);

  // The measurement at iteration k ≥ 0; k < 0: desired image number −1 − k, under the desired
  // lighting.
  Measurement measure(const Pose<double>& cMo, int iteration);
  // The desired measurement as an operator teaches it: the moments averaged over `frames`
  // images taken at the desired pose (the noise of one image would bias s* for the whole run);
  // the image is the first one's.
  Measurement measure_desired(const Pose<double>& cdMo, int frames);
  // The dense moments of an image from elsewhere (a real camera, a file): binarised and measured
  // with the tracker's camera model as the simulated images are. visible_fraction is 1 when any
  // object pixel is found (a real image says nothing of what is outside it).
  Measurement measure_image(const cv::Mat1b& image) const;
  // The image alone, for pictures (initial, desired, final).
  cv::Mat1b render(const Pose<double>& cMo, int iteration, sim::RenderStats* stats = nullptr) const;

  const sim::PlanarScene& scene() const { return scene_; }

 private:
  Measurement measure_dense(const Pose<double>& cMo, int iteration) const;
  Measurement measure_points(const Pose<double>& cMo, int iteration);
  sim::PlanarScene scene_at(int iteration) const;

  const Scenario* scenario_;
  sim::PlanarScene scene_;
  std::vector<Eigen::Vector2d> points_;  // object frame, points mode
  sim::PlanarRenderer renderer_;
  DenseMomentEngine engine_;
  std::mt19937_64 rng_;
};

// The planar object a scenario describes (complex shape, rectangle, ellipse, polygon, bitmap).
sim::PlanarObject make_object(const ObjectSpec& spec, const std::string& scenario_file);
sim::SimCamera sim_camera(const CameraIntrinsics& camera);

}  // namespace vservo::sil
