#include "vservo/hal/simulated_arm.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace vservo::hal {
namespace {

constexpr double kMaxSubSteps = 1e7;  // 10⁴ s at 1 ms: far beyond any test, and an int

const ArmParameters& validated(const ArmParameters& parameters) {
  validate(parameters);
  return parameters;
}

}  // namespace

SimulatedArm::SimulatedArm(const ArmParameters& parameters, const Vector6d& q0)
    : parameters_(validated(parameters)), resolver_(parameters), q_(q0) {
  for (int i = 0; i < 6; ++i) {
    if (!std::isfinite(q0(i)) || q0(i) < parameters.joint_lower(i) || q0(i) > parameters.joint_upper(i)) {
      throw std::invalid_argument("SimulatedArm: initial position of joint " + std::to_string(i + 1) +
                                  " is not finite or outside its limits");
    }
  }
}

void SimulatedArm::stop() {
  mode_ = Mode::stopped;
  velocity_.setZero();
  twist_.setZero();
  resolution_ = ResolvedVelocity{};
}

hal::ArmStatus SimulatedArm::do_enable() {
  stop();
  since_command_ = 0.0;
  limit_reached_ = false;
  enabled_ = true;
  return hal::ArmStatus::ok;
}

void SimulatedArm::do_emergency_stop() {
  stop();
  enabled_ = false;
}

hal::ArmStatus SimulatedArm::do_read_joint_state(hal::JointState& out) const {
  out.position = q_.cast<float>();
  out.velocity = velocity_.cast<float>();
  return hal::ArmStatus::ok;
}

bool SimulatedArm::within_limits(const Vector6d& q) const {
  return (q.array() >= parameters_.joint_lower.array()).all() && (q.array() <= parameters_.joint_upper.array()).all();
}

bool SimulatedArm::lookahead_crosses_limit(const Vector6d& joint_velocity) const {
  return !within_limits(q_ + parameters_.limit_lookahead * joint_velocity);
}

hal::ArmStatus SimulatedArm::do_command_camera_velocity(const hal::CameraTwist& twist) {
  since_command_ = 0.0;
  if (limit_reached_) {
    limit_reached_ = false;
    stop();
    return hal::ArmStatus::limit;
  }
  const Twist<double> requested = twist.cast<double>();
  const ResolvedVelocity resolved = resolver_.resolve(q_, requested);
  if (resolved.status == ResolverStatus::invalid_twist) {
    stop();
    return hal::ArmStatus::invalid_command;
  }
  if (lookahead_crosses_limit(resolved.joint_velocity)) {
    stop();
    return hal::ArmStatus::limit;
  }
  mode_ = Mode::camera_twist;
  twist_ = requested;
  resolution_ = resolved;
  velocity_ = resolved.joint_velocity;
  return resolved.status == ResolverStatus::singular ? hal::ArmStatus::singular : hal::ArmStatus::ok;
}

hal::ArmStatus SimulatedArm::do_command_joint_velocity(const hal::JointVector& velocity) {
  since_command_ = 0.0;
  if (limit_reached_) {
    limit_reached_ = false;
    stop();
    return hal::ArmStatus::limit;
  }
  const Vector6d requested = velocity.cast<double>();
  const Vector6d scaled = joint_speed_scale(requested, parameters_.max_joint_speed) * requested;
  if (lookahead_crosses_limit(scaled)) {
    stop();
    return hal::ArmStatus::limit;
  }
  stop();
  mode_ = Mode::joint_velocity;
  velocity_ = scaled;
  return hal::ArmStatus::ok;
}

Vector6d SimulatedArm::camera_rate(const Vector6d& q) const { return resolver_.resolve(q, twist_).joint_velocity; }

// One sub-step from q_: exact for a constant joint velocity, classical RK4 on q̇ = f(q) for a held
// camera twist (velocity_ is f(q_) already).
Vector6d SimulatedArm::step(double h) const {
  if (mode_ == Mode::joint_velocity) return q_ + h * velocity_;
  const Vector6d k1 = velocity_;
  const Vector6d k2 = camera_rate(q_ + 0.5 * h * k1);
  const Vector6d k3 = camera_rate(q_ + 0.5 * h * k2);
  const Vector6d k4 = camera_rate(q_ + h * k3);
  return q_ + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

// The sub-step q_ → next leaves the limits: move along it to the first contact, stop there.
void SimulatedArm::stop_at_limit(const Vector6d& next) {
  const Vector6d delta = next - q_;
  double fraction = 1.0;
  for (int i = 0; i < 6; ++i) {
    if (next(i) > parameters_.joint_upper(i))
      fraction = std::min(fraction, (parameters_.joint_upper(i) - q_(i)) / delta(i));
    if (next(i) < parameters_.joint_lower(i))
      fraction = std::min(fraction, (parameters_.joint_lower(i) - q_(i)) / delta(i));
  }
  q_ = (q_ + std::max(fraction, 0.0) * delta).cwiseMax(parameters_.joint_lower).cwiseMin(parameters_.joint_upper);
  stop();
  limit_reached_ = true;
}

void SimulatedArm::advance(double dt) {
  const double sub_steps = std::ceil(dt / parameters_.max_integration_step);
  if (!std::isfinite(dt) || dt < 0.0 || sub_steps > kMaxSubSteps) {
    throw std::invalid_argument("SimulatedArm::advance: dt must be finite, >= 0 and at most 1e7 sub-steps long");
  }
  if (!enabled_ || mode_ == Mode::stopped || dt == 0.0) return;
  const double left = parameters_.command_timeout - since_command_;
  since_command_ += dt;
  if (dt < left) {
    integrate(dt);
    return;
  }
  integrate(std::max(left, 0.0));  // moving until the watchdog's time, then stopped
  do_emergency_stop();
  ++watchdog_stops_;
}

void SimulatedArm::integrate(double dt) {
  if (mode_ == Mode::stopped || dt <= 0.0) return;
  const double sub_steps = std::ceil(dt / parameters_.max_integration_step);
  const int steps = std::max(1, static_cast<int>(sub_steps));
  const double h = dt / steps;
  for (int k = 0; k < steps; ++k) {
    const Vector6d next = step(h);
    if (!within_limits(next)) {
      stop_at_limit(next);
      return;
    }
    q_ = next;
    if (mode_ == Mode::camera_twist) {
      resolution_ = resolver_.resolve(q_, twist_);
      velocity_ = resolution_.joint_velocity;
    }
  }
}

}  // namespace vservo::hal
