// The controller for the scalar types the firmware ships with, compiled under firmware flags
// (no exceptions, no RTTI, double promotion refused) so any violation fails the build here; and
// the configuration's conversion to the fixed-point scalar.
#include "vservo/app/controller.hpp"
#include "vservo/app/controller_config_cast.hpp"
#include "vservo/app/controller_scalar.hpp"

namespace vservo::app {

template class Controller<double>;
template class Controller<float>;
template class Controller<FixedScalar>;

template ControllerConfig<FixedScalar> scalar_cast<FixedScalar, double>(const ControllerConfig<double>&);

}  // namespace vservo::app
