// Whether a camera pose shows the whole planar object of a scenario, a margin inside the image
// border: the test a random start of the basin benchmark must pass before it is run.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "vservo/common/se3.hpp"
#include "vservo/sil/scenario.hpp"
#include "vservo/sim/planar/sim_camera.hpp"

namespace vservo::sil {

class ObjectInView {
 public:
  // The outline of the scenario's object (its polygon rings or traced bitmap) and, for a points
  // measurement, its tracked points; the scenario's true camera. Throws as the scenario camera does
  // for an unreadable bitmap.
  explicit ObjectInView(const Scenario& scenario);

  // Every outline vertex and point in front of the camera and projected at least margin_px inside
  // the image (pixel centres at integer coordinates: [margin, width − 1 − margin]). A polygon's
  // projection is a polygon (without distortion), so its vertices inside mean all of it inside.
  bool operator()(const Pose<double>& cMo, double margin_px) const;

 private:
  std::vector<Eigen::Vector3d> points_;  // object frame, metres
  sim::SimCamera camera_;
};

}  // namespace vservo::sil
