// The controller for the scalar types the firmware ships with, compiled under firmware flags
// (no exceptions, no RTTI, double promotion refused) so any violation fails the build here.
#include "vservo/app/controller.hpp"
#include "vservo/app/controller_scalar.hpp"

namespace vservo::app {

template class Controller<double>;
template class Controller<float>;
template class Controller<FixedScalar>;

}  // namespace vservo::app
