// The controller for the scalar types the firmware ships with, compiled under firmware flags
// (no exceptions, no RTTI, double promotion refused) so any violation fails the build here.
#include "vservo/app/controller.hpp"

namespace vservo::app {

template class Controller<double>;
template class Controller<float>;

}  // namespace vservo::app
