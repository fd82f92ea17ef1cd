#include "vservo/sil/telemetry_camera_pose.hpp"

#include "vservo/sil/scenario_arm.hpp"

namespace vservo::sil {

TelemetryCameraPose::TelemetryCameraPose(const Scenario& scenario, const ControllerLink& link)
    : scenario_(&scenario), link_(&link), kinematics_(scenario_arm(scenario).parameters),
      motion_(scenario.motion, scenario.time_at(scenario.motion.from_iteration)) {}

Pose<double> TelemetryCameraPose::operator()() {
  const Pose<double> base_M_camera = kinematics_.base_M_camera(link_->telemetry().joint_position);
  if (!object_placed_) {
    base_M_object_ = base_M_camera * scenario_->initial_pose;
    object_placed_ = true;
  }
  return base_M_camera.inverse() * motion_.base_M_object(base_M_object_, scenario_->time_at(images_++));
}

}  // namespace vservo::sil
