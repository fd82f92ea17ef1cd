// The header-only backends (bus-only arm, loopback bus, simulated clock, POSIX clock, the SLCAN
// codec and bus over a SerialPort) compiled once on their own
// under the project's warnings: no other library source includes them, so without this source
// neither a build without tests nor clang-tidy (which sees headers only through sources) would
// check them.
#include "vservo/hal/bus_only_arm.hpp"
#include "vservo/hal/loopback_bus.hpp"
#include "vservo/hal/posix_clock.hpp"
#include "vservo/hal/serial_port.hpp"
#include "vservo/hal/slcan_bus.hpp"
#include "vservo/hal/slcan_codec.hpp"
#include "vservo/hal/simulated_clock.hpp"
