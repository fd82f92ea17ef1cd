// The camera pose of a simulated camera whose arm is in another process (vs-sim over CAN against
// vs-controller's simulated arm): forward kinematics of the scenario's arm at the joint state the
// controller last published (JointPosition), the object placed — as in the one-process loop —
// where the scenario's initial pose puts it in front of the camera at the first joint state, and
// moved from there by the scenario's object motion (image k at time k·T).
#pragma once

#include "vservo/hal/arm_kinematics.hpp"
#include "vservo/host/controller_link.hpp"
#include "vservo/sil/object_motion.hpp"
#include "vservo/sil/scenario.hpp"

namespace vservo::sil {

class TelemetryCameraPose {
 public:
  TelemetryCameraPose(const Scenario& scenario, const ControllerLink& link);

  // cMo of the next image, at the newest joint telemetry.
  Pose<double> operator()();

 private:
  const Scenario* scenario_;
  const ControllerLink* link_;
  hal::ArmKinematics kinematics_;
  ObjectMotion motion_;
  Pose<double> base_M_object_ = Pose<double>::Identity();  // at time 0
  bool object_placed_ = false;
  int images_ = 0;
};

}  // namespace vservo::sil
