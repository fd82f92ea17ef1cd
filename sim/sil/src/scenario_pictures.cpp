#include "vservo/sil/scenario_pictures.hpp"

namespace vservo::sil {

runner::RunPictures scenario_pictures(const Scenario& scenario, const SimulatedCamera& camera,
                                      const std::vector<runner::IterationRecord>& records,
                                      const runner::FeatureNames& names, const Pose<double>& final_cMo) {
  runner::RunPictures p;
  p.title = scenario.name;
  p.names = names;
  p.desired_image = camera.render(scenario.desired_pose, -1);
  if (!records.empty()) {
    p.initial_image = camera.render(records.front().cMo, 0);
    p.final_image = camera.render(final_cMo, records.back().iteration);
  }
  for (const auto& polygon : camera.scene().object.polygons) {
    std::vector<Eigen::Vector3d> outline;
    outline.reserve(polygon.size());
    for (const Eigen::Vector2d& v : polygon) outline.emplace_back(v.x(), v.y(), 0.0);
    p.object_outlines.push_back(outline);
  }
  p.desired_cMo = scenario.desired_pose;
  return p;
}

}  // namespace vservo::sil
