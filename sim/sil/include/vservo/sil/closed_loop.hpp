// The software-in-the-loop closed loop of one scenario, in one process and in lockstep (DESIGN.md,
// "Process topology"): each period the simulated tracker measures the image of the true camera
// pose and sends it over the loopback CAN bus; the real controller application (firmware/app)
// steps once, commanding the simulated arm through the HAL; the arm moves for one period of
// simulated time. The host side speaks the protocol through ControllerLink, exactly as the
// separate host process does, so nothing here shortcuts the wire.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "vservo/app/controller.hpp"
#include "vservo/hal/loopback_bus.hpp"
#include "vservo/hal/simulated_clock.hpp"
#include "vservo/host/controller_link.hpp"
#include "vservo/sil/iteration_record.hpp"
#include "vservo/sil/run_summary.hpp"
#include "vservo/sil/scenario.hpp"
#include "vservo/sil/simulated_tracker.hpp"
#include "vservo/hal/simulated_arm.hpp"

namespace vservo::sil {

// A scenario that cannot start: its desired image is unusable, the controller refuses the
// reference, the arm cannot be enabled. what() says which.
class SetupError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class ClosedLoop {
 public:
  // Builds the world: the arm at its home configuration, the object placed so that the camera
  // sees it from the scenario's initial pose; measures the desired image; configures and enables
  // the controller over the bus. Throws SetupError when that fails.
  explicit ClosedLoop(const Scenario& scenario);
  ~ClosedLoop();
  ClosedLoop(const ClosedLoop&) = delete;
  ClosedLoop& operator=(const ClosedLoop&) = delete;

  // One period; false once the run is over (converged, fault, or iteration limit).
  bool step();
  // Runs to the end; `progress` (may be empty) is called after every iteration.
  void run(const std::function<void(const IterationRecord&)>& progress = {});

  const std::vector<IterationRecord>& records() const { return records_; }
  RunSummary summary() const;

  const Scenario& scenario() const { return scenario_; }
  const FeatureConfig& feature_config() const;
  Pose<double> camera_to_object() const;    // the true cMo now
  Pose<double> base_to_object() const { return base_M_object_; }
  Pose<double> base_to_camera() const;
  const Measurement& desired_measurement() const { return desired_; }
  SimulatedTracker& tracker() { return tracker_; }

 private:
  void configure_controller();
  void exchange();  // one controller step and the telemetry it publishes

  Scenario scenario_;
  hal::SimulatedClock clock_;
  hal::LoopbackBus bus_;
  hal::LoopbackNode controller_node_;
  hal::LoopbackNode host_node_;
  hal::SimulatedArm arm_;
  std::unique_ptr<app::Controller<double>> controller_;
  ControllerLink link_;
  SimulatedTracker tracker_;
  Pose<double> base_M_object_;
  Measurement desired_;
  std::vector<IterationRecord> records_;
  int iteration_ = 0;
  int converged_at_ = -1;  // iteration at which the controller first reported convergence
  bool finished_ = false;
  std::string stop_reason_;
};

}  // namespace vservo::sil
