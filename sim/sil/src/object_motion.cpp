#include "vservo/sil/object_motion.hpp"

#include <cmath>

namespace vservo::sil {

namespace {

// The periods of the three axes of a hand motion: not multiples of one another, so the path is no
// simple back-and-forth.
constexpr double kAxisPeriodRatio[3] = {1.0, 2.0 / 3.0, 0.5};

// The ramp in of a hand motion: 0 at τ = 0, 1 from τ = 1 on, with zero slope at both ends.
double ramp(double tau) { return tau >= 1.0 ? 1.0 : 0.5 * (1.0 - std::cos(M_PI * tau)); }

}  // namespace

ObjectMotion::ObjectMotion(const ObjectMotionSpec& spec, double start_time_s) : spec_(spec), start_s_(start_time_s) {}

Pose<double> ObjectMotion::base_M_object(const Pose<double>& base_M_object, double t) const {
  const double elapsed = t - start_s_;
  if (spec_.kind == MotionKind::none || elapsed <= 0.0) return base_M_object;
  if (spec_.kind == MotionKind::conveyor) {
    Pose<double> moved = base_M_object;
    moved.translation() += spec_.velocity * elapsed;
    return moved;
  }
  const double envelope = ramp(elapsed / spec_.period_s);
  Eigen::Vector3d offset;
  Eigen::Vector3d rotation;
  for (int k = 0; k < 3; ++k) {
    const double phase = std::sin(2.0 * M_PI * elapsed / (spec_.period_s * kAxisPeriodRatio[k]));
    offset(k) = envelope * spec_.translation_amplitude(k) * phase;
    rotation(k) = envelope * spec_.rotation_amplitude_deg(k) * (M_PI / 180.0) * phase;
  }
  Pose<double> moved = base_M_object;
  moved.translation() += offset;
  moved.linear() = base_M_object.linear() * rotation_exp<double>(rotation);
  return moved;
}

}  // namespace vservo::sil
