#include "vservo/sil/start_outcome.hpp"

#include <chrono>
#include <cstdio>
#include <cmath>
#include <optional>

#include "vservo/hal/camera_velocity_resolver.hpp"
#include "vservo/sil/closed_loop.hpp"

namespace vservo::sil {

namespace {

using protocol::FaultCode;
using protocol::SupervisorState;

constexpr double kWhole = 0.999;  // a visible fraction below this: part of the object left the image

struct RunEnd {
  runner::RunSummary summary;
  std::optional<MomentSet<double>> last_moments;  // of the last image measured
  double last_visible_fraction = 1.0;
};

// Why the controller refused the last image's moments: its own moment servo asked again.
std::string refusal(const ClosedLoop& loop, const RunEnd& end, FaultCode fault) {
  const app::Controller<double>* in_double = loop.controller().in_double();
  if (end.last_moments && in_double != nullptr) {
    const auto& c = *in_double;
    MomentServo<double> servo = c.moment_servo();  // a copy: stepping moves a pose estimate's warm start
    const MomentServoStep<double> again = servo.step(*end.last_moments, c.config().law);
    if (again.feature_status != FeatureStatus::ok) return std::string("features: ") + to_string(again.feature_status);
    if (again.command.status != ControlStatus::ok) return to_string(again.command.status);
  }
  return fault == FaultCode::ill_conditioned ? "interaction matrix refused" : "invalid measurement";
}

// Why the arm refused the last command: the twist the controller computed from the last moments
// (it zeroes its own once the arm refuses), resolved again at the arm's configuration, judged as
// the simulated arm judges it (hal/simulated_arm.hpp): a singular resolution, a look-ahead past
// a joint limit, or a joint stopped at its limit during the last period.
std::string arm_refusal(const ClosedLoop& loop, const RunEnd& end) {
  const hal::SimulatedArm& arm = loop.arm();
  const hal::ArmParameters& p = arm.parameters();
  const hal::Vector6d& q = arm.joint_positions();
  constexpr double kAtLimit = 1e-3;  // rad
  if (((q - p.joint_lower).array() < kAtLimit).any() || ((p.joint_upper - q).array() < kAtLimit).any()) {
    return "joint limit";
  }
  const app::Controller<double>* in_double = loop.controller().in_double();
  if (!end.last_moments || in_double == nullptr) return "arm fault";
  const auto& c = *in_double;
  MomentServo<double> servo = c.moment_servo();  // a copy: stepping moves a pose estimate's warm start
  const Twist<double> tried = servo.step(*end.last_moments, c.config().law).command.velocity;
  const hal::ResolvedVelocity r =
      hal::CameraVelocityResolver(p).resolve(q, tried.cast<float>().cast<double>());
  if (r.status == hal::ResolverStatus::singular) return "arm singularity";
  const hal::Vector6d ahead = q + p.limit_lookahead * r.joint_velocity;
  if ((ahead.array() < p.joint_lower.array()).any() || (ahead.array() > p.joint_upper.array()).any()) {
    return "joint limit";
  }
  return "arm fault";
}

std::string fault_cause(const ClosedLoop& loop, const RunEnd& end, FaultCode fault) {
  switch (fault) {
    case FaultCode::joint_limit: return "joint limit";
    case FaultCode::arm_fault: return arm_refusal(loop, end);
    case FaultCode::ill_conditioned:
    case FaultCode::invalid_measurement:
      if (end.last_visible_fraction < kWhole) return "object out of view";
      return refusal(loop, end, fault);
    case FaultCode::stale_measurement:
    case FaultCode::tracking_lost:
      return end.last_visible_fraction < kWhole ? "object out of view" : protocol::to_string(fault);
    default: return protocol::to_string(fault);
  }
}

// The joint nearest to its limit, e.g. "joint 5 at 119.8 deg (limits -120..120)"; at a wrist
// singularity, where q5 stands tells which.
std::string joint_at_limit(const hal::SimulatedArm& arm) {
  const hal::Vector6d& q = arm.joint_positions();
  const hal::Vector6d& lo = arm.parameters().joint_lower;
  const hal::Vector6d& hi = arm.parameters().joint_upper;
  const hal::Vector6d margin = (q - lo).cwiseMin(hi - q);
  int k = 0;
  margin.minCoeff(&k);
  char text[96];
  (void)std::snprintf(text, sizeof text, "joint %d at %.1f deg (limits %.0f..%.0f)", k + 1, q(k) * 180.0 / M_PI,
                      lo(k) * 180.0 / M_PI, hi(k) * 180.0 / M_PI);
  return text;
}

void judge(const ClosedLoop& loop, const RunEnd& end, const StartTolerance& tolerance, StartOutcome& out) {
  const std::vector<runner::IterationRecord>& records = loop.records();
  const FaultCode fault = records.empty() ? FaultCode::none : records.back().fault;
  const bool faulted = !records.empty() && records.back().state == SupervisorState::fault;
  const bool at_pose =
      out.translation_error_mm <= tolerance.translation_m * 1e3 && out.rotation_error_deg <= tolerance.rotation_deg;
  out.detail = end.summary.stop_reason;
  if (faulted) {
    out.cause = fault_cause(loop, end, fault);
    if (out.cause == "joint limit" || out.cause == "arm singularity") out.detail += ", " + joint_at_limit(loop.arm());
  } else if (at_pose) {
    out.success = true;
    out.cause = "none";
  } else if (out.controller_converged) {
    out.cause = "converged elsewhere";
  } else if (end.last_visible_fraction < kWhole) {
    out.cause = "object out of view";
  } else {
    out.cause = end.summary.stop_reason == "iteration limit" ? "stall" : end.summary.stop_reason;
  }
  if (end.last_visible_fraction < kWhole) {
    out.detail += ", " + std::to_string(100.0 * end.last_visible_fraction) + " % of the object in view";
  }
}

// The camera's distance to the desired pose: translation (m) and rotation (deg). For a
// centro-symmetric object (controller.centro_symmetric) the desired pose turned by π about the
// object's normal shows the same image, and the nearer of the two counts.
struct PoseDistance {
  double translation_m;
  double rotation_deg;
};

PoseDistance distance_to_desired(const Scenario& scenario, const Pose<double>& cMo) {
  const auto distance = [&](const Pose<double>& desired) {
    const Pose<double> cdMc = desired * cMo.inverse();
    return PoseDistance{cdMc.translation().norm(), theta_u(Eigen::Matrix3d(cdMc.linear())).norm() * 180.0 / M_PI};
  };
  const PoseDistance direct = distance(scenario.desired_pose);
  if (!scenario.controller.centro_symmetric) return direct;
  Pose<double> half_turn = Pose<double>::Identity();
  half_turn.linear() = Eigen::Matrix3d(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ()));
  const PoseDistance turned = distance(scenario.desired_pose * half_turn);
  return turned.rotation_deg < direct.rotation_deg ? turned : direct;
}

int settled_at(const Scenario& scenario, const std::vector<runner::IterationRecord>& records,
               const StartTolerance& tolerance) {
  int settled = -1;
  for (auto r = records.rbegin(); r != records.rend(); ++r) {
    const PoseDistance d = distance_to_desired(scenario, r->cMo);
    if (!(d.translation_m <= tolerance.translation_m && d.rotation_deg <= tolerance.rotation_deg)) break;
    settled = r->iteration;
  }
  return settled;
}

void measure_end(const ClosedLoop& loop, StartOutcome& out) {
  const PoseDistance d = distance_to_desired(loop.scenario(), loop.camera_to_object());
  out.translation_error_mm = d.translation_m * 1e3;
  out.rotation_error_deg = d.rotation_deg;
}

}  // namespace

StartOutcome run_start(const Scenario& scenario, const StartTolerance& tolerance) {
  const auto start = std::chrono::steady_clock::now();
  StartOutcome out;
  std::optional<ClosedLoop> loop;
  try {
    loop.emplace(scenario);
  } catch (const UnreachableStart& e) {
    out.cause = kOutOfReach;
    out.detail = e.what();
    out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return out;
  } catch (const SetupError& e) {
    out.cause = "setup refused";
    out.detail = e.what();
    out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return out;
  }
  RunEnd end;
  loop->set_frame_observer(
      [&end](const source::Frame&, const measurement::Observation& o, const runner::IterationRecord& r) {
        end.last_moments = o.valid ? std::optional<MomentSet<double>>(o.moments) : std::nullopt;
        end.last_visible_fraction = r.visible_fraction;
      });
  loop->run();
  end.summary = loop->summary();
  out.iterations = end.summary.iterations;
  out.converged_at = end.summary.converged_at;
  out.controller_converged = end.summary.converged;
  out.min_visible_fraction = end.summary.min_visible_fraction;
  if (!loop->records().empty()) {
    out.initial_error_norm = loop->records().front().error_norm;
    out.final_error_norm = loop->records().back().error_norm;
  }
  measure_end(*loop, out);
  out.settled_at = settled_at(loop->scenario(), loop->records(), tolerance);
  judge(*loop, end, tolerance, out);
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace vservo::sil
