#include "vservo/sil/scenario_pictures.hpp"

namespace vservo::sil {

runner::RunPictures scenario_pictures(const Scenario& scenario, const ScenarioCamera& camera,
                                      const std::vector<runner::IterationRecord>& records,
                                      const runner::FeatureNames& names, const Pose<double>& final_cMo) {
  runner::RunPictures p;
  p.title = scenario.name;
  p.names = names;
  p.desired_image = camera.picture(scenario.desired_pose, -1);
  if (!records.empty()) {
    p.initial_image = camera.picture(records.front().cMo, 0);
    p.final_image = camera.picture(final_cMo, records.back().iteration);
  }
  p.object_outlines = camera.object_outlines();
  p.desired_cMo = scenario.desired_pose;
  return p;
}

}  // namespace vservo::sil
