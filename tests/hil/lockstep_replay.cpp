// The host's float controller on the Cortex-M lockstep image's inputs: a candump -L capture of the
// image's closed loop (tests/hil/target_loop_test.py) is fed, frames from the other nodes only and
// in their recorded order, to the host build of app::Controller<float> set up as the lockstep
// image sets up its own (lockstep_controller_image.cpp: a bus-only arm, the image's session seed,
// its default configuration, a simulated clock moving one period per measurement, the step rule of
// protocol/step_trigger.hpp). It writes the frames this controller sends as a candump -L log, for
// the test to compare sample by sample with the image's: the same code on the same inputs, so they
// differ only by float rounding (the M7's fused multiply-adds, another libm).
//
// Usage: float_lockstep_replay CAPTURE KEY_FILE OUT_LOG; exit 0 when the capture was read and
// replayed, 1 when a file cannot be read or written (a host test tool: exceptions only at start).
#include <cstdio>
#include <string>

#include "vservo/app/controller.hpp"
#include "vservo/hal/bus_only_arm.hpp"
#include "vservo/hal/candump_log.hpp"
#include "vservo/hal/key_file.hpp"
#include "vservo/hal/seeded_random_source.hpp"
#include "vservo/hal/simulated_clock.hpp"
#include "vservo/ports/linux/lockstep_bus.hpp"
#include "vservo/ports/linux/recording_bus.hpp"

using namespace vservo;

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: float_lockstep_replay CAPTURE KEY_FILE OUT_LOG\n");
    return 1;
  }
  const hal::CandumpLog capture = hal::read_candump_log(argv[1]);
  if (!capture.ok()) {
    std::fprintf(stderr, "float_lockstep_replay: %s: %s\n", argv[1], capture.error.c_str());
    return 1;
  }
  protocol::AesKey key{};
  try {
    key = hal::read_key_file(argv[2]);
  } catch (const hal::KeyFileError& e) {
    std::fprintf(stderr, "float_lockstep_replay: %s\n", e.what());
    return 1;
  }
  linux_port::RecordingBus sink;
  linux_port::LockstepBus bus(sink, -1);
  hal::SimulatedClock clock(0);
  hal::BusOnlyArm arm;
  hal::SeededRandomSource random(0x5EED);  // lockstep_controller_image.cpp's seed
  app::ControllerConfig<float> config{};
  config.key = key;
  app::Controller<float> controller(bus, arm, clock, random, config);
  for (const hal::ReceivedFrame& f : capture.frames) {
    const protocol::MessageSpec* spec = protocol::find_message(f.frame.id);
    if (spec != nullptr && spec->sender == protocol::Node::controller) continue;
    const protocol::StepTrigger trigger = bus.push_frame(f);
    if (trigger == protocol::StepTrigger::none) continue;
    controller.step();
    if (trigger == protocol::StepTrigger::measurement) clock.advance(config.period_us);
  }
  hal::CandumpWriter writer;
  if (!writer.open(argv[3], "replay")) {
    std::fprintf(stderr, "float_lockstep_replay: cannot write %s\n", argv[3]);
    return 1;
  }
  for (const protocol::CanFrame& frame : sink.sent()) writer.write(hal::ReceivedFrame{frame, 0});
  if (!writer.close()) return 1;
  std::fprintf(stderr, "float_lockstep_replay: %zu frames of the capture, %zu sent by the float controller\n",
               capture.frames.size(), sink.sent().size());
  return 0;
}
