// The controller application in the same process as the host, on a loopback CAN bus, in lockstep
// simulated time (the SITL shape of docs/architecture.md, in one process): each image's frames go over the bus, the
// controller steps once, commanding the simulated arm through the HAL, and the arm moves for one
// period. The host side reaches it only through the protocol (link()), so nothing shortcuts the
// wire; what a separate process could not tell (the feature errors) is read from the object. The
// controller computes in the scalar asked for (double unless told otherwise).
#pragma once

#include <memory>

#include "vservo/app/controller_config.hpp"
#include "vservo/hal/loopback_bus.hpp"
#include "vservo/hal/seeded_random_source.hpp"
#include "vservo/hal/simulated_arm.hpp"
#include "vservo/hal/simulated_clock.hpp"
#include "vservo/runner/controller_connection.hpp"
#include "vservo/sil/controller_under_test.hpp"

namespace vservo::sil {

class InProcessController final : public runner::ControllerConnection {
 public:
  InProcessController(hal::SimulatedArm& arm, const app::ControllerConfig<double>& config,
                      ControllerScalar scalar = ControllerScalar::double_precision);

  ControllerLink& link() override { return link_; }
  void start(const runner::ServoSettings& settings, double desired_depth,
             const measurement::Observation& desired) override;
  void note_image(runner::IterationRecord& record) override;
  bool after_image() override;
  void note_step(runner::IterationRecord& record) override;
  void finish() override {}

  const ControllerUnderTest& controller() const { return *controller_; }

 private:
  void exchange();  // one controller step and the telemetry it publishes
  static protocol::AesKey ephemeral_key();
  app::ControllerConfig<double> with_key(app::ControllerConfig<double> config) const;

  hal::SimulatedArm* arm_;
  std::uint32_t period_us_;
  hal::SimulatedClock clock_;
  hal::LoopbackBus bus_;
  hal::LoopbackNode controller_node_;
  hal::LoopbackNode host_node_;
  hal::SeededRandomSource random_;  // lockstep simulation: reproducible sessions
  protocol::AesKey key_;
  std::unique_ptr<ControllerUnderTest> controller_;
  ControllerLink link_;
};

}  // namespace vservo::sil
