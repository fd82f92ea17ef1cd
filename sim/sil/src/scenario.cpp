#include "vservo/sil/scenario.hpp"

namespace vservo::sil {

double Scenario::told_desired_depth() const {
  return controller.desired_depth > 0.0 ? controller.desired_depth : desired_pose.translation().z();
}

LightingPhase Scenario::lighting_at(int iteration) const {
  std::size_t current = 0;
  for (std::size_t k = 0; k < lighting.size(); ++k) {
    if (lighting[k].from_iteration <= iteration) current = k;
  }
  LightingPhase out = lighting[current];
  const int into = iteration - out.from_iteration;
  if (current == 0 || out.ramp_iterations <= 0 || into >= out.ramp_iterations) return out;
  const LightingPhase& before = lighting[current - 1];
  const double p = static_cast<double>(into + 1) / (out.ramp_iterations + 1);
  out.gain = before.gain + p * (out.gain - before.gain);
  out.offset = before.offset + p * (out.offset - before.offset);
  return out;
}

Pose<double> pose_from_vector(const std::array<double, 6>& translation_and_theta_u_deg) {
  const std::array<double, 6>& v = translation_and_theta_u_deg;
  constexpr double kDegree = M_PI / 180.0;
  Pose<double> pose = Pose<double>::Identity();
  pose.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
  pose.linear() = rotation_exp<double>(Eigen::Vector3d(v[3], v[4], v[5]) * kDegree);
  return pose;
}

}  // namespace vservo::sil
