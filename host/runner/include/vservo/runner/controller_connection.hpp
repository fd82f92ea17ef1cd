// How the run loop reaches the controller: the controller application in the same process on a
// loopback bus (the simulation), or a separate process over SocketCAN, in lockstep or free-running.
// Either way every setting, command and measurement goes through the CAN protocol (link()); what
// differs is only how the controller's step is waited for and what can be read back from it.
#pragma once

#include "vservo/host/controller_link.hpp"
#include "vservo/measurement/observation.hpp"
#include "vservo/runner/iteration_record.hpp"
#include "vservo/runner/servo_settings.hpp"

namespace vservo::runner {

// The controller did not start: it refused a setting or the reference, or never answered.
class StartError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class ControllerConnection {
 public:
  virtual ~ControllerConnection() = default;
  ControllerConnection() = default;
  ControllerConnection(const ControllerConnection&) = delete;
  ControllerConnection& operator=(const ControllerConnection&) = delete;

  virtual ControllerLink& link() = 0;
  // Sends the settings and the reference (send_servo_settings), enables the controller and waits
  // until it servoes; throws StartError saying why it does not.
  virtual void start(const ServoSettings& settings, double desired_depth, const measurement::Observation& desired) = 0;
  // Before each image: free-running waits for the image's time. False when the run must stop
  // (a stop signal).
  virtual bool before_image() { return true; }
  // At the image's time, before its measurement goes out: the joint state the record keeps.
  virtual void note_image(IterationRecord& record) = 0;
  // After the image's frames went out: the controller's step for it (in-process: the step and the
  // arm's motion over one period; lockstep over CAN: waiting for the step's telemetry). False when
  // the controller stopped answering; stop_reason() says why.
  virtual bool after_image() = 0;
  // What the controller did in that step: state, fault, error, velocity.
  virtual void note_step(IterationRecord& record) = 0;
  // Leaves the controller disabled (zero velocity), whatever ended the run.
  virtual void finish() = 0;
  virtual const char* stop_reason() const { return "the controller stopped answering"; }
};

}  // namespace vservo::runner
