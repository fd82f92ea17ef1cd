#include "vservo/sil/controller_under_test.hpp"

#include "vservo/app/controller_config_cast.hpp"
#include "vservo/app/controller_scalar.hpp"

namespace vservo::sil {

namespace {

template <typename S>
constexpr ControllerScalar scalar_of() {
  if constexpr (std::is_same_v<S, double>) {
    return ControllerScalar::double_precision;
  } else if constexpr (std::is_same_v<S, float>) {
    return ControllerScalar::single_precision;
  } else {
    return ControllerScalar::fixed_point;
  }
}

template <typename S>
class ControllerOf final : public ControllerUnderTest {
 public:
  ControllerOf(hal::CanBus& bus, hal::Arm& arm, const hal::Clock& clock, hal::RandomSource& random,
               const app::ControllerConfig<double>& config)
      : config_(config), controller_(bus, arm, clock, random, app::scalar_cast<S>(config)) {}

  void step() override { controller_.step(); }
  ControllerScalar scalar() const override { return scalar_of<S>(); }
  protocol::SupervisorState state() const override { return controller_.state(); }
  protocol::FaultCode fault() const override { return controller_.fault(); }
  protocol::ServoMode mode() const override { return controller_.mode(); }
  const app::ControllerCounters& counters() const override { return controller_.counters(); }
  FeatureVector<double> error() const override { return controller_.error().template cast<double>(); }
  double error_norm() const override { return static_cast<double>(controller_.error_norm()); }
  Twist<double> velocity() const override { return controller_.velocity().template cast<double>(); }
  MomentLaw moment_law() const override { return controller_.moment_servo().law(); }
  const FeatureConfig& feature_config() const override { return controller_.moment_servo().config(); }
  InteractionMatrix<double> desired_interaction() const override {
    return controller_.moment_servo().desired_interaction().template cast<double>();
  }
  const app::ControllerConfig<double>& config() const override { return config_; }
  const app::Controller<double>* in_double() const override {
    if constexpr (std::is_same_v<S, double>) {
      return &controller_;
    } else {
      return nullptr;
    }
  }

 private:
  app::ControllerConfig<double> config_;
  app::Controller<S> controller_;
};

}  // namespace

std::unique_ptr<ControllerUnderTest> make_controller_under_test(ControllerScalar scalar, hal::CanBus& bus,
                                                                hal::Arm& arm, const hal::Clock& clock,
                                                                hal::RandomSource& random,
                                                                const app::ControllerConfig<double>& config) {
  switch (scalar) {
    case ControllerScalar::single_precision:
      return std::make_unique<ControllerOf<float>>(bus, arm, clock, random, config);
    case ControllerScalar::fixed_point:
      return std::make_unique<ControllerOf<app::FixedScalar>>(bus, arm, clock, random, config);
    case ControllerScalar::double_precision: break;
  }
  return std::make_unique<ControllerOf<double>>(bus, arm, clock, random, config);
}

}  // namespace vservo::sil
