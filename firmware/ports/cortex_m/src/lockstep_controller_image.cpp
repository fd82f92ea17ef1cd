// The lockstep controller image: controller_image.cpp's controller, bus and arm, stepping not on
// its clock's period but once per tracker image, when the frame that completes the measurement has arrived
// (protocol/step_trigger.hpp, the rule of vs-controller --mode lockstep), and at once on a
// command. Its clock is simulated and moves one control period per measurement, so a closed loop
// with a simulated camera and a simulated arm (vs-sim --can and vs-arm in lockstep) is the same
// run however fast QEMU's TCG emulation and the serial line happen to be (docs/hil.md, "The
// Cortex-M image in the loop"). A test image: on silicon a real arm moves in real time, and the
// image to flash is vservo_controller.
#include "vservo/app/controller.hpp"
#include "vservo/hal/bus_only_arm.hpp"
#include "vservo/hal/lockstep_queue_bus.hpp"
#include "vservo/hal/seeded_random_source.hpp"
#include "vservo/hal/simulated_clock.hpp"
#include "vservo/hal/slcan_bus.hpp"
#include "vservo/port/bus_key.hpp"
#include "vservo/port/cmsdk_timer_clock.hpp"
#include "vservo/port/cmsdk_uart.hpp"
#include "vservo/port/image_scalar.hpp"
#include "vservo/port/mps2_board.hpp"

namespace {
// Frames for the controller between two triggers: a tracker image brings about 19 (the moment
// sample's frames, the tracking status, settings), the start-up burst of settings more; 128 is
// several times either, in 3 KiB.
constexpr std::size_t kQueueFrames = 128;
}  // namespace

int main() {
  using namespace vservo;
  static port::CmsdkTimerClock clock(port::kTimer0Base, port::kApbHz, port::kCoreHz);
  static port::CmsdkUart uart(port::kCoreHz, port::kSlcanBaud);
  static hal::SlcanBus line(uart, clock);
  static hal::LockstepQueueBus<kQueueFrames> bus(line);
  static hal::SimulatedClock simulated_clock(0);
  static hal::BusOnlyArm arm;
  // The seed of controller_image.cpp: both images draw the same sessions.
  static hal::SeededRandomSource random(0x5EED);
  // controller_image.cpp's scalar: float on a core with an FPU, fixed point on one without.
  static app::ControllerConfig<port::ImageScalar> config{};
  config.key = port::installed_bus_key();
  static app::Controller<port::ImageScalar> controller(bus, arm, simulated_clock, random, config);
  for (;;) {
    const protocol::StepTrigger trigger = bus.take_until_trigger();
    if (trigger == protocol::StepTrigger::none) {
      // Idle until the next interrupt: a byte on UART0, or SysTick within a millisecond.
      clock.wait_until(clock.now_us() + 1U);
      continue;
    }
    controller.step();
    if (trigger == protocol::StepTrigger::measurement) simulated_clock.advance(config.period_us);
  }
}
