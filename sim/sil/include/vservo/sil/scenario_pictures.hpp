// The pictures of a scenario's run (runner::write_run_plots): the desired, initial and final
// images rendered by its simulated camera, and the object's outline and the desired camera pose for
// the trajectory plot.
#pragma once

#include <vector>

#include "vservo/runner/iteration_record.hpp"
#include "vservo/runner/run_plots.hpp"
#include "vservo/sil/scenario_camera.hpp"

namespace vservo::sil {

// `final_cMo`: where the camera ended (after the last step's motion, in one process).
runner::RunPictures scenario_pictures(const Scenario& scenario, const ScenarioCamera& camera,
                                      const std::vector<runner::IterationRecord>& records,
                                      const runner::FeatureNames& names, const Pose<double>& final_cMo);

}  // namespace vservo::sil
