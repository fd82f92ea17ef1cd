#include "vservo/sil/closed_loop.hpp"

#include <Eigen/SVD>
#include <filesystem>

#include "vservo/sil/scenario_arm.hpp"
#include "vservo/sil/scenario_settings.hpp"

namespace vservo::sil {

namespace {

using protocol::CommandCode;
using protocol::SupervisorState;

hal::SimulatedArm make_arm(const Scenario& s) {
  const ScenarioArm arm = scenario_arm(s);
  return hal::SimulatedArm(arm.parameters, arm.home);
}

double rotation_angle(const Pose<double>& pose) { return theta_u(Eigen::Matrix3d(pose.linear())).norm(); }

void check_link(const LinkStatus& status, const char* what) {
  if (!status.ok()) throw SetupError(std::string("cannot send ") + what + ": " + describe(status));
}

}  // namespace

ClosedLoop::ClosedLoop(const Scenario& scenario)
    : scenario_(scenario),
      clock_(0),
      bus_(clock_),
      controller_node_(bus_),
      host_node_(bus_),
      arm_(make_arm(scenario_)),
      link_(host_node_),
      tracker_(scenario_) {
  controller_ = std::make_unique<app::Controller<double>>(controller_node_, arm_, clock_,
                                                          scenario_controller_config(scenario_, arm_.parameters()));
  // The object is where the scenario's initial pose puts it in front of the camera at home.
  base_M_object_ = arm_.base_M_camera() * scenario_.initial_pose;
  desired_ = tracker_.measure_desired(scenario_.desired_pose, scenario_.desired_frames);
  if (!desired_.visible) throw SetupError("the object is not visible in the desired image");
  if (desired_.visible_fraction < 0.999) {
    throw SetupError("the object is not entirely in the desired image (" +
                     std::to_string(100.0 * desired_.visible_fraction) + " % visible)");
  }
  configure_controller();
}

ClosedLoop::~ClosedLoop() = default;

void ClosedLoop::exchange() {
  controller_->step();
  link_.poll();
}

void ClosedLoop::configure_controller() {
  const SettingsStatus settings = send_scenario_settings(link_, scenario_, desired_.moments);
  if (!settings.ok()) throw SetupError(std::string("cannot send ") + settings.message + ": " + describe(settings.status));
  exchange();
  if (controller_->counters().commands_refused > 0) throw SetupError("the controller refused a setting or the desired moments");
  // The controller fixes s* and L* from the desired moments when it is enabled.
  check_link(link_.command(CommandCode::enable), "ControllerCommand enable");
  exchange();
  if (controller_->state() != SupervisorState::servoing) {
    throw SetupError(std::string("the controller did not start servoing: ") + protocol::to_string(controller_->fault()));
  }
}

const FeatureConfig& ClosedLoop::feature_config() const { return controller_->moment_servo().config(); }

Pose<double> ClosedLoop::base_to_camera() const { return arm_.base_M_camera(); }

Pose<double> ClosedLoop::camera_to_object() const { return arm_.base_M_camera().inverse() * base_M_object_; }

bool ClosedLoop::step() {
  if (finished_) return false;
  const double dt = scenario_.controller.period_ms * 1e-3;
  IterationRecord r;
  r.iteration = iteration_;
  r.time_s = iteration_ * dt;
  r.cMo = camera_to_object();
  const Pose<double> cdMc = scenario_.desired_pose * r.cMo.inverse();
  r.translation_error_m = cdMc.translation().norm();
  r.rotation_error_rad = rotation_angle(cdMc);
  r.joints = arm_.joint_positions();

  const Measurement m = tracker_.measure(r.cMo, iteration_);
  r.visible_fraction = m.visible_fraction;
  r.threshold = m.threshold;
  const int images = iteration_ + 1;
  if (m.visible) {
    link_.moments(m.moments);
    link_.tracking(protocol::TrackingState::tracking, images, 0.0);
  } else {
    link_.tracking(protocol::TrackingState::lost, images, 0.0);
  }
  exchange();
  r.state = controller_->state();
  r.fault = controller_->fault();
  r.error = controller_->error();
  r.error_norm = controller_->error_norm();
  r.velocity = controller_->velocity();
  records_.push_back(r);

  arm_.advance(dt);
  clock_.advance(static_cast<std::uint64_t>(scenario_.controller.period_ms) * 1000U);
  ++iteration_;

  if (r.state == SupervisorState::converged && converged_at_ < 0) converged_at_ = r.iteration;
  if (r.state == SupervisorState::fault) {
    finished_ = true;
    stop_reason_ = std::string("fault: ") + protocol::to_string(r.fault);
  } else if (converged_at_ >= 0 && scenario_.run.stop_when_converged &&
             iteration_ > converged_at_ + scenario_.run.extra_iterations) {
    finished_ = true;
    stop_reason_ = "converged";
  } else if (iteration_ >= scenario_.run.max_iterations) {
    finished_ = true;
    stop_reason_ = "iteration limit";
  }
  return !finished_;
}

void ClosedLoop::run(const std::function<void(const IterationRecord&)>& progress) {
  while (!finished_) {
    step();
    if (progress && !records_.empty()) progress(records_.back());
  }
}

RunSummary ClosedLoop::summary() const {
  RunSummary s;
  s.scenario = scenario_.name;
  summarise_records(records_, s);
  s.converged = !records_.empty() && records_.back().state != SupervisorState::fault && converged_at_ >= 0 &&
                records_.back().state == SupervisorState::converged;
  s.converged_at = converged_at_;
  s.stop_reason = finished_ ? stop_reason_ : "running";
  const FeatureConfig& config = feature_config();
  s.invariants = std::string(invariant_name(config.first)) + ", " + invariant_name(config.second);
  const Eigen::JacobiSVD<Eigen::Matrix<double, 6, 6>> svd(controller_->moment_servo().desired_interaction());
  const auto& sigma = svd.singularValues();
  s.desired_condition_number = sigma(5) > 0.0 ? sigma(0) / sigma(5) : INFINITY;
  return s;
}

}  // namespace vservo::sil
