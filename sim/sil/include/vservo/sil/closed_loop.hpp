// The software-in-the-loop closed loop of one scenario, in one process and in lockstep
// (docs/architecture.md, "Host data flow"): the host's run loop takes each image from the simulated
// camera at the true camera pose (the object where its motion has carried it by then), measures it
// with the host's own measurement (dense or discrete moments in the tracker's possibly wrong camera
// model, or the pose of the 3D model from the edge tracker) and sends it over the loopback CAN bus
// to the real controller application, which steps once, commanding the simulated arm; the arm
// moves for one period of simulated time.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "vservo/hal/simulated_arm.hpp"
#include "vservo/measurement/measurement.hpp"
#include "vservo/runner/run_loop.hpp"
#include "vservo/runner/run_plots.hpp"
#include "vservo/sil/in_process_controller.hpp"
#include "vservo/sil/object_motion.hpp"
#include "vservo/sil/scenario.hpp"
#include "vservo/sil/scenario_camera.hpp"

namespace vservo::sil {

// A scenario that cannot start: its desired image is unusable, the controller refuses the
// reference, the arm cannot be enabled. what() says which.
class SetupError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The arm cannot hold the camera at the initial pose (arm.home_at desired): the start is outside
// the arm's workspace, not a case the servo was given.
class UnreachableStart : public SetupError {
 public:
  using SetupError::SetupError;
};

class ClosedLoop {
 public:
  // Builds the world: the arm at its home configuration, the object placed so that the camera
  // sees it from the scenario's initial pose; teaches the desired image; configures and enables
  // the controller over the bus. Throws SetupError when that fails.
  explicit ClosedLoop(const Scenario& scenario);
  ~ClosedLoop();
  ClosedLoop(const ClosedLoop&) = delete;
  ClosedLoop& operator=(const ClosedLoop&) = delete;

  // One period; false once the run is over (converged, fault, or iteration limit).
  bool step() { return loop_->step(); }
  // Runs to the end; `progress` (may be empty) is called after every iteration.
  void run(const std::function<void(const runner::IterationRecord&)>& progress = {}) { loop_->run(progress); }

  const std::vector<runner::IterationRecord>& records() const { return loop_->records(); }
  runner::RunSummary summary() const;
  // The run's pictures: desired, initial and final images, and the object for the trajectory.
  runner::RunPictures pictures() const;

  const Scenario& scenario() const { return scenario_; }
  // The moment servo's features (a moment scenario's).
  const FeatureConfig& feature_config() const;
  Pose<double> camera_to_object() const;  // the true cMo now
  Pose<double> base_to_object() const;    // where the object is now
  Pose<double> base_to_camera() const { return arm_.base_M_camera(); }
  const runner::TaughtReference& desired() const { return desired_; }
  // The controller application and the arm, for telling why a run ended as it did.
  const ControllerUnderTest& controller() const { return controller_.controller(); }
  const hal::SimulatedArm& arm() const { return arm_; }
  ScenarioCamera& camera() { return *camera_; }
  // Observers of every image (the frame, its observation, its record), e.g. an overlay video.
  void set_frame_observer(runner::RunLoop::FrameObserver observer) { loop_->set_frame_observer(std::move(observer)); }

 private:
  std::string reference_refusal() const;

  Scenario scenario_;
  hal::SimulatedArm arm_;
  Pose<double> base_M_object_;  // at time 0
  ObjectMotion motion_;
  int images_taken_ = 0;
  std::unique_ptr<ScenarioCamera> camera_;
  std::unique_ptr<measurement::Measurement> measurement_;
  InProcessController controller_;
  runner::TaughtReference desired_;
  std::unique_ptr<runner::RunLoop> loop_;
};

}  // namespace vservo::sil
