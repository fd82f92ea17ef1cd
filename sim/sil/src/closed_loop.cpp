#include "vservo/sil/closed_loop.hpp"

#include <Eigen/SVD>
#include <cmath>

#include "vservo/measurement/dense_moment_measurement.hpp"
#include "vservo/measurement/point_moment_measurement.hpp"
#include "vservo/runner/run_log.hpp"
#include "vservo/sil/scenario_arm.hpp"
#include "vservo/sil/scenario_pictures.hpp"

namespace vservo::sil {

namespace {

hal::SimulatedArm make_arm(const Scenario& s) {
  const ScenarioArm arm = scenario_arm(s);
  return hal::SimulatedArm(arm.parameters, arm.home);
}

runner::RunLoopSettings loop_settings(const Scenario& s) {
  runner::RunLoopSettings settings;
  settings.run = s.run;
  settings.period_s = s.controller.period_ms * 1e-3;
  settings.desired_cMo = s.desired_pose;
  return settings;
}

}  // namespace

std::unique_ptr<measurement::Measurement> scenario_measurement(const Scenario& scenario, std::size_t point_count) {
  if (scenario.measurement == MeasurementKind::points) {
    return std::make_unique<measurement::PointMomentMeasurement>(scenario.tracker_camera, point_count);
  }
  return std::make_unique<measurement::DenseMomentMeasurement>(scenario.tracker_camera, scenario.binarization);
}

ClosedLoop::ClosedLoop(const Scenario& scenario)
    : scenario_(scenario),
      arm_(make_arm(scenario_)),
      // The object is where the scenario's initial pose puts it in front of the camera at home.
      base_M_object_(arm_.base_M_camera() * scenario_.initial_pose),
      camera_(scenario_, [this] { return camera_to_object(); }),
      measurement_(scenario_measurement(scenario_, camera_.point_count())),
      controller_(arm_, scenario_controller_config(scenario_, arm_.parameters())) {
  DesiredImages desired_images(camera_, scenario_.desired_pose);
  try {
    desired_ = runner::teach_desired(*measurement_, desired_images, scenario_.desired_frames);
  } catch (const std::runtime_error& e) {
    throw SetupError(std::string("the desired image: ") + e.what());
  }
  const double visible = desired_.min_visible_fraction.value_or(1.0);
  if (visible < 0.999) {
    throw SetupError("the object is not entirely in the desired image (" + std::to_string(100.0 * visible) +
                     " % visible)");
  }
  try {
    controller_.start(scenario_.controller, scenario_.told_desired_depth(), desired_.observation);
  } catch (const runner::StartError& e) {
    throw SetupError(e.what());
  }
  loop_ = std::make_unique<runner::RunLoop>(camera_, *measurement_, controller_, loop_settings(scenario_));
}

ClosedLoop::~ClosedLoop() = default;

const FeatureConfig& ClosedLoop::feature_config() const { return controller_.controller().moment_servo().config(); }

Pose<double> ClosedLoop::camera_to_object() const { return arm_.base_M_camera().inverse() * base_M_object_; }

runner::RunSummary ClosedLoop::summary() const {
  runner::RunSummary s = loop_->summary(scenario_.name);
  const FeatureConfig& config = feature_config();
  s.invariants = std::string(invariant_name(config.first)) + ", " + invariant_name(config.second);
  const Eigen::JacobiSVD<Eigen::Matrix<double, 6, 6>> svd(controller_.controller().moment_servo().desired_interaction());
  const auto& sigma = svd.singularValues();
  s.desired_condition_number = sigma(5) > 0.0 ? sigma(0) / sigma(5) : INFINITY;
  return s;
}

runner::RunPictures ClosedLoop::pictures() const {
  runner::RunPictures p = scenario_pictures(scenario_, camera_, records(), runner::feature_names(feature_config()),
                                            camera_to_object());
  // The taught reference's own first image (the pictures' one has other noise).
  if (!desired_.image.empty()) p.desired_image = desired_.image;
  return p;
}

}  // namespace vservo::sil
