// The controller application of a simulation in the scalar the run asks for
// (controller_scalar.hpp), behind one interface: the in-process controller steps it and reads what
// a log records (state, fault, s − s*, the commanded twist) in double, whatever it computes in.
// Its configuration is given in double and converted once (app/controller_config_cast.hpp).
#pragma once

#include <memory>

#include "vservo/app/controller.hpp"
#include "vservo/sil/controller_scalar.hpp"

namespace vservo::sil {

class ControllerUnderTest {
 public:
  virtual ~ControllerUnderTest() = default;
  ControllerUnderTest() = default;
  ControllerUnderTest(const ControllerUnderTest&) = delete;
  ControllerUnderTest& operator=(const ControllerUnderTest&) = delete;

  virtual void step() = 0;
  virtual ControllerScalar scalar() const = 0;
  virtual protocol::SupervisorState state() const = 0;
  virtual protocol::FaultCode fault() const = 0;
  virtual protocol::ServoMode mode() const = 0;
  virtual const app::ControllerCounters& counters() const = 0;
  virtual FeatureVector<double> error() const = 0;
  virtual double error_norm() const = 0;
  virtual Twist<double> velocity() const = 0;
  virtual MomentLaw moment_law() const = 0;
  virtual const FeatureConfig& feature_config() const = 0;
  virtual InteractionMatrix<double> desired_interaction() const = 0;
  // The configuration as given (before any conversion).
  virtual const app::ControllerConfig<double>& config() const = 0;
  // The controller itself when it computes in double (the basin's diagnostics step its moment
  // servo again), else null.
  virtual const app::Controller<double>* in_double() const = 0;
};

std::unique_ptr<ControllerUnderTest> make_controller_under_test(ControllerScalar scalar, hal::CanBus& bus,
                                                                hal::Arm& arm, const hal::Clock& clock,
                                                                hal::RandomSource& random,
                                                                const app::ControllerConfig<double>& config);

}  // namespace vservo::sil
