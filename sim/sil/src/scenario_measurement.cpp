#include "vservo/sil/scenario_measurement.hpp"

#include <stdexcept>

#include "vservo/host/file_next_to.hpp"
#include "vservo/measurement/dense_moment_measurement.hpp"
#include "vservo/measurement/model_pose_measurement.hpp"
#include "vservo/measurement/point_moment_measurement.hpp"
#include "vservo/measurement/tracked_point_moment_measurement.hpp"
#include "vservo/sil/scenario_file.hpp"
#include "vservo/sil/simulated_model_camera.hpp"
#include "vservo/sim/scene/cao_writer.hpp"
#include "vservo/sim/scene/object_catalogue.hpp"
#include "vservo/tracker/tracker_parameters.hpp"

namespace vservo::sil {

namespace {

tracker::TrackerParameters scenario_tracker_parameters(const Scenario& s) {
  if (s.model.tracker_parameters.empty()) return {};
  try {
    return tracker::load_tracker_parameters(file_next_to(s.model.tracker_parameters, s.source));
  } catch (const tracker::TrackerParameterError& e) {
    throw ScenarioError(s.source + ": model.tracker_parameters: " + e.what());
  }
}

std::unique_ptr<measurement::Measurement> pose_measurement(const Scenario& s, const Pose<double>& initial) {
  return std::make_unique<measurement::ModelPoseMeasurement>(scenario_cao_model(s), s.tracker_camera,
                                                              scenario_tracker_parameters(s), initial);
}

// The points are chosen in desired image 0 — the first image the operator teaching the reference
// takes — by the tracker's camera, which sees what the true camera renders.
std::unique_ptr<measurement::Measurement> tracked_point_measurement(const Scenario& s, ScenarioCamera& camera) {
  const cv::Mat1b desired = camera.frame_at(s.desired_pose, -1).image;
  measurement::TrackedPointMomentCreation created =
      measurement::TrackedPointMomentMeasurement::create(desired, s.tracker_camera, s.tracked_points);
  if (!created.measurement) throw ScenarioError(s.source + ": tracked_points: " + created.error);
  return std::move(created.measurement);
}

}  // namespace

tracker::CaoModel scenario_cao_model(const Scenario& s) {
  const tracker::CaoLoadResult loaded = tracker::load_cao(sim::scene::to_cao(
      sim::scene::object_model(s.model.object)));
  if (!loaded.model) throw std::logic_error("the scene's own model does not read back: " + tracker::describe(loaded.error));
  return *loaded.model;
}

std::unique_ptr<measurement::Measurement> scenario_measurement(const Scenario& scenario, ScenarioCamera& camera) {
  switch (scenario.measurement) {
    case MeasurementKind::points:
      return std::make_unique<measurement::PointMomentMeasurement>(scenario.tracker_camera, camera.point_count());
    case MeasurementKind::tracked_points: return tracked_point_measurement(scenario, camera);
    case MeasurementKind::pose:
      return pose_measurement(scenario, scenario.initial_pose * pose_from_vector(scenario.model.initialisation_error));
    case MeasurementKind::dense: break;
  }
  return std::make_unique<measurement::DenseMomentMeasurement>(scenario.tracker_camera, scenario.binarization);
}

std::unique_ptr<measurement::Measurement> reference_measurement(const Scenario& scenario, ScenarioCamera& camera,
                                                                const measurement::Measurement& servo) {
  if (scenario.measurement == MeasurementKind::pose) return pose_measurement(scenario, scenario.desired_pose);
  if (scenario.measurement == MeasurementKind::tracked_points) {
    const auto* tracked = dynamic_cast<const measurement::TrackedPointMomentMeasurement*>(&servo);
    if (tracked == nullptr) throw std::logic_error("reference_measurement: not the scenario's tracked-point measurement");
    return measurement::TrackedPointMomentMeasurement::like(*tracked);
  }
  return scenario_measurement(scenario, camera);
}

}  // namespace vservo::sil
