#include "vservo/sil/closed_loop.hpp"

#include <Eigen/SVD>
#include <cmath>
#include <optional>

#include "vservo/hal/inverse_kinematics.hpp"
#include "vservo/runner/run_log.hpp"
#include "vservo/sil/scenario_arm.hpp"
#include "vservo/sil/scenario_measurement.hpp"
#include "vservo/sil/scenario_pictures.hpp"

namespace vservo::sil {

namespace {

// The arm at home (arm.home_at start), or where it holds the camera at the initial pose when home
// holds it at the desired pose (arm.home_at desired): the object is then where the desired pose
// puts it in front of the camera at home.
hal::SimulatedArm make_arm(const Scenario& s) {
  const ScenarioArm arm = scenario_arm(s);
  if (s.arm.home_at == ArmHome::at_start) return hal::SimulatedArm(arm.parameters, arm.home);
  const hal::ArmKinematics kinematics(arm.parameters);
  const Pose<double> base_M_object = kinematics.base_M_camera(arm.home) * s.desired_pose;
  const std::optional<hal::Vector6d> start =
      hal::reach_camera_pose(arm.parameters, base_M_object * s.initial_pose.inverse(), arm.home);
  if (!start) {
    throw UnreachableStart("the arm cannot reach the initial pose from its home at the desired pose (arm.home_at)");
  }
  return hal::SimulatedArm(arm.parameters, *start);
}

// The scenario's controller scalar, refused when its controller cannot serve the scenario: the
// fixed-point moment servo takes the wire's normalised moments, from which it computes the
// decoupled features only (the plane-pose law fits raw moments, which underflow in fixed point:
// docs/math.md, "The controller in fixed point").
ControllerScalar served_scalar(const Scenario& s) {
  const bool plane_pose =
      s.measurement != MeasurementKind::pose && s.controller.moment_law == runner::MomentLawChoice::plane_pose;
  if (s.controller_scalar == ControllerScalar::fixed_point && plane_pose) {
    throw SetupError("the fixed-point controller does not implement the plane-pose moment law: give "
                     "controller.moment_law: decoupled, or run.controller_scalar: double or float");
  }
  return s.controller_scalar;
}

runner::RunLoopSettings loop_settings(const Scenario& s) {
  runner::RunLoopSettings settings;
  settings.run = s.run;
  settings.period_s = s.controller.period_ms * 1e-3;
  settings.desired_cMo = s.desired_pose;
  return settings;
}

}  // namespace

ClosedLoop::ClosedLoop(const Scenario& scenario)
    : scenario_(scenario),
      arm_(make_arm(scenario_)),
      // The object is where the scenario's initial pose puts it in front of the camera at home.
      base_M_object_(arm_.base_M_camera() * scenario_.initial_pose),
      motion_(scenario_.motion, scenario_.time_at(scenario_.motion.from_iteration)),
      // Image k is taken at time k·T, the object where its motion has carried it by then.
      camera_(scenario_camera(scenario_,
                              [this] {
                                const Pose<double> base_M_object =
                                    motion_.base_M_object(base_M_object_, scenario_.time_at(images_taken_++));
                                return arm_.base_M_camera().inverse() * base_M_object;
                              })),
      measurement_(scenario_measurement(scenario_, *camera_)),
      controller_(arm_, scenario_controller_config(scenario_, arm_.parameters()), served_scalar(scenario_)) {
  DesiredImages desired_images(*camera_, scenario_.desired_pose);
  try {
    const std::unique_ptr<measurement::Measurement> teacher = reference_measurement(scenario_, *camera_, *measurement_);
    desired_ = runner::teach_desired(*teacher, desired_images, scenario_.desired_frames);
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
    throw SetupError(e.what() + reference_refusal());
  }
  loop_ = std::make_unique<runner::RunLoop>(*camera_, *measurement_, controller_, loop_settings(scenario_));
}

ClosedLoop::~ClosedLoop() = default;

// Why the controller could not fix s* and L* from the taught moments, asked of a moment servo
// with the settings it was given; empty when that is not the reason.
std::string ClosedLoop::reference_refusal() const {
  if (scenario_.measurement == MeasurementKind::pose) return "";
  const app::ControllerConfig<double>& c = controller_.controller().config();  // as given, in double
  MomentServo<double> probe;
  const FeatureStatus status = probe.set_desired(desired_.observation.moments, c.desired_depth, c.moments);
  return status == FeatureStatus::ok ? "" : std::string(" (the desired moments: ") + to_string(status) + ")";
}

const FeatureConfig& ClosedLoop::feature_config() const { return controller_.controller().feature_config(); }

Pose<double> ClosedLoop::base_to_object() const {
  return motion_.base_M_object(base_M_object_, scenario_.time_at(images_taken_));
}

Pose<double> ClosedLoop::camera_to_object() const { return arm_.base_M_camera().inverse() * base_to_object(); }

runner::RunSummary ClosedLoop::summary() const {
  runner::RunSummary s = loop_->summary(scenario_.name);
  if (scenario_.measurement == MeasurementKind::pose) return s;
  if (controller_.controller().moment_law() == MomentLaw::plane_pose) {
    s.invariants = "none: the plane-pose law";
    return s;
  }
  const FeatureConfig& config = feature_config();
  s.invariants = std::string(invariant_name(config.first)) + ", " + invariant_name(config.second);
  const Eigen::JacobiSVD<Eigen::Matrix<double, 6, 6>> svd(controller_.controller().desired_interaction());
  const auto& sigma = svd.singularValues();
  s.desired_condition_number = sigma(5) > 0.0 ? sigma(0) / sigma(5) : INFINITY;
  return s;
}

runner::RunPictures ClosedLoop::pictures() const {
  const bool pose_features = scenario_.measurement == MeasurementKind::pose ||
                             controller_.controller().moment_law() == MomentLaw::plane_pose;
  const runner::FeatureNames names =
      pose_features ? runner::pose_feature_names() : runner::feature_names(feature_config());
  runner::RunPictures p = scenario_pictures(scenario_, *camera_, records(), names, camera_to_object());
  // The taught reference's own first image (the pictures' one has other noise).
  if (!desired_.image.empty()) p.desired_image = desired_.image;
  return p;
}

}  // namespace vservo::sil
