// The installation's control period, read from the installation page of flash beside the bus key
// (.control_period in the .installation section, mps2.ld). This build programs it from
// VSERVO_IMAGE_PERIOD_MS at configure time (default 20 ms, the catalogue's period); an installation
// whose CAN line carries fewer frames (an SLCAN adapter on a serial port) programs a longer one.
// A period outside app::kMinPeriodUs … kMaxPeriodUs makes the configuration invalid: the
// controller stays in its configuration fault.
#pragma once

#include <cstdint>

namespace vservo::port {

std::uint32_t installed_control_period_us();

}  // namespace vservo::port
