// The header-only backends (bus-only arm, loopback bus, simulated clock, POSIX clock, the SLCAN
// codec and bus over a SerialPort, the lockstep queue over another bus) compiled once on their own
// under the project's warnings: no other library source includes them, so without this source
// neither a build without tests nor clang-tidy (which sees headers only through sources) would
// check them.
#include "vservo/hal/bus_only_arm.hpp"
#include "vservo/hal/lockstep_queue_bus.hpp"
#include "vservo/hal/loopback_bus.hpp"
#include "vservo/hal/posix_clock.hpp"
#include "vservo/hal/serial_port.hpp"
#include "vservo/hal/slcan_bus.hpp"
#include "vservo/hal/slcan_codec.hpp"
#include "vservo/hal/simulated_clock.hpp"

// A template: one instantiation, the Cortex-M lockstep image's size, so that its code is compiled
// and analysed here too.
template class vservo::hal::LockstepQueueBus<128>;
