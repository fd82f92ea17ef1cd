// The in-process controller connection: the reference's kind selects the servo (moments or the 2½D
// pose servo) through the same CAN frames a separate process would get, and a reference the
// controller cannot use stops the start with a StartError instead of a run.
#include <catch2/catch.hpp>

#include "vservo/hal/arm_parameters.hpp"
#include "vservo/sil/in_process_controller.hpp"

using namespace vservo;

namespace {

app::ControllerConfig<double> config_of(const hal::ArmParameters& arm) {
  app::ControllerConfig<double> c;
  c.period_us = 20000;
  c.joint_lower = arm.joint_lower.cast<float>();
  c.joint_upper = arm.joint_upper.cast<float>();
  c.max_joint_speed = arm.max_joint_speed.cast<float>();
  return c;
}

}  // namespace

TEST_CASE("a_pose_reference_starts_the_pose_servo") {
  const hal::ArmParameters parameters = hal::viper850_parameters();
  hal::SimulatedArm arm(parameters, parameters.home);
  sil::InProcessController controller(arm, config_of(parameters));
  measurement::Observation desired;
  desired.kind = measurement::ObservationKind::pose;
  desired.valid = true;
  desired.cMo.translation() = Eigen::Vector3d(0.0, 0.0, 0.5);
  controller.start(runner::ServoSettings{}, 0.5, desired);
  CHECK(controller.controller().state() == protocol::SupervisorState::servoing);
  CHECK(controller.controller().mode() == protocol::ServoMode::pose);
}

TEST_CASE("a_reference_the_controller_refuses_is_a_start_error") {
  const hal::ArmParameters parameters = hal::viper850_parameters();
  hal::SimulatedArm arm(parameters, parameters.home);
  sil::InProcessController controller(arm, config_of(parameters));
  measurement::Observation desired;  // moments of nothing: no object
  desired.kind = measurement::ObservationKind::moments;
  desired.moments.m.fill(0.0);
  CHECK_THROWS_AS(controller.start(runner::ServoSettings{}, 0.5, desired), runner::StartError);
  CHECK(controller.controller().state() != protocol::SupervisorState::servoing);
}
