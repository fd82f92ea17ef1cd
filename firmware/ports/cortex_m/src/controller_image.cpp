// The controller image: the same app::Controller as the linux port, in float on a core with an FPU
// and in fixed point on one without (image_scalar.hpp), on the MPS2 board's
// hardware — an APB timer for time (cmsdk_timer_clock.hpp), the CAN bus as SLCAN over UART0 (a
// host attaches it with slcand, as it would a USB-CAN adapter), an arm reached only through the
// bus (hal/bus_only). One control step per period, the core idle (WFI) in between. Links with the
// heap banned.
//
// The bus key and the control period come from the installation page of flash (bus_key.hpp,
// control_period.hpp). The session values come from a seeded
// generator: QEMU's MPS2 boards have no random number generator, so this image draws the same
// sessions at every boot (docs/safety.md, "What is not protected"); a board's port backs
// hal::RandomSource with its TRNG.
#include "vservo/app/controller.hpp"
#include "vservo/hal/bus_only_arm.hpp"
#include "vservo/hal/seeded_random_source.hpp"
#include "vservo/hal/slcan_bus.hpp"
#include "vservo/port/bus_key.hpp"
#include "vservo/port/cmsdk_timer_clock.hpp"
#include "vservo/port/cmsdk_uart.hpp"
#include "vservo/port/control_period.hpp"
#include "vservo/port/image_scalar.hpp"
#include "vservo/port/mps2_board.hpp"

int main() {
  using namespace vservo;
  static port::CmsdkTimerClock clock(port::kTimer0Base, port::kApbHz, port::kCoreHz);
  static port::CmsdkUart uart(port::kCoreHz, port::kSlcanBaud);
  static hal::SlcanBus bus(uart, clock);
  static hal::BusOnlyArm arm;
  static hal::SeededRandomSource random(0x5EED);
  static app::ControllerConfig<port::ImageScalar> config{};
  config.key = port::installed_bus_key();
  config.period_us = port::installed_control_period_us();
  static app::Controller<port::ImageScalar> controller(bus, arm, clock, random, config);
  // A period the configuration refuses leaves the controller in its fault; it still steps, at the
  // catalogue's period, to say so on the bus.
  const bool period_valid = config.period_us >= app::kMinPeriodUs && config.period_us <= app::kMaxPeriodUs;
  const std::uint32_t step_us = period_valid ? config.period_us : 1000U * protocol::kControlPeriodMs;
  std::uint64_t next = clock.now_us();
  for (;;) {
    controller.step();
    next += step_us;
    clock.wait_until(next);
  }
}
