#include "vservo/sil/scenario_camera.hpp"

#include "vservo/sil/simulated_camera.hpp"
#include "vservo/sil/simulated_model_camera.hpp"

namespace vservo::sil {

std::unique_ptr<ScenarioCamera> scenario_camera(const Scenario& scenario, CameraPoseProvider pose) {
  if (scenario.measurement == MeasurementKind::pose) {
    return std::make_unique<SimulatedModelCamera>(scenario, std::move(pose));
  }
  return std::make_unique<SimulatedCamera>(scenario, std::move(pose));
}

bool DesiredImages::next(source::Frame& frame) {
  frame = camera_->frame_at(cdMo_, -1 - taken_);
  frame.index = taken_++;
  return true;
}

}  // namespace vservo::sil
