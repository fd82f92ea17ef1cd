// The host's controller on the Cortex-M lockstep image's inputs: a candump -L capture of the
// image's closed loop (tests/hil/target_loop_test.py) is fed, frames from the other nodes only and
// in their recorded order, to the host build of app::Controller in the image's scalar (float on a
// core with an FPU, the fixed-point format on one without: port/image_scalar.hpp), set up as the
// lockstep image sets up its own (lockstep_controller_image.cpp: a bus-only arm, the image's
// session seed, its default configuration, a simulated clock moving one period per measurement,
// the step rule of protocol/step_trigger.hpp). It writes the frames this controller sends as a
// candump -L log, for the test to compare sample by sample with the image's: the same code on the
// same inputs, so in float they differ only by rounding (the M7's fused multiply-adds, another
// libm), and in fixed point, integer arithmetic on both, not at all unless a conversion from
// float differs.
//
// Usage: lockstep_replay [--scalar float|fixed] CAPTURE KEY_FILE OUT_LOG (float by default); exit 0
// when the capture was read and replayed, 1 when a file cannot be read or written, 2 on a bad
// command line (a host test tool: exceptions only at start).
#include <cstdio>
#include <cstring>
#include <string>

#include "vservo/app/controller.hpp"
#include "vservo/app/controller_scalar.hpp"
#include "vservo/hal/bus_only_arm.hpp"
#include "vservo/hal/candump_log.hpp"
#include "vservo/hal/key_file.hpp"
#include "vservo/hal/seeded_random_source.hpp"
#include "vservo/hal/simulated_clock.hpp"
#include "vservo/ports/linux/lockstep_bus.hpp"
#include "vservo/ports/linux/recording_bus.hpp"

using namespace vservo;

namespace {

constexpr const char* kUsage = "usage: lockstep_replay [--scalar float|fixed] CAPTURE KEY_FILE OUT_LOG\n";

// The capture replayed into the controller in scalar T; the frames it sent go to sink.
template <typename T>
void replay(const hal::CandumpLog& capture, const protocol::AesKey& key, linux_port::RecordingBus& sink) {
  linux_port::LockstepBus bus(sink, -1);
  hal::SimulatedClock clock(0);
  hal::BusOnlyArm arm;
  hal::SeededRandomSource random(0x5EED);  // lockstep_controller_image.cpp's seed
  app::ControllerConfig<T> config{};
  config.key = key;
  app::Controller<T> controller(bus, arm, clock, random, config);
  for (const hal::ReceivedFrame& f : capture.frames) {
    const protocol::MessageSpec* spec = protocol::find_message(f.frame.id);
    if (spec != nullptr && spec->sender == protocol::Node::controller) continue;
    const protocol::StepTrigger trigger = bus.push_frame(f);
    if (trigger == protocol::StepTrigger::none) continue;
    controller.step();
    if (trigger == protocol::StepTrigger::measurement) clock.advance(config.period_us);
  }
}

}  // namespace

int main(int argc, char** argv) {
  bool fixed_point = false;
  int first = 1;
  if (argc > 2 && std::strcmp(argv[1], "--scalar") == 0) {
    const std::string scalar = argv[2];
    if (scalar != "float" && scalar != "fixed") {
      std::fprintf(stderr, "lockstep_replay: --scalar: '%s' is neither float nor fixed\n%s", argv[2], kUsage);
      return 2;
    }
    fixed_point = scalar == "fixed";
    first = 3;
  }
  if (argc - first != 3) {
    std::fprintf(stderr, "%s", kUsage);
    return 2;
  }
  const char* capture_path = argv[first];
  const char* key_path = argv[first + 1];
  const char* out_path = argv[first + 2];
  const hal::CandumpLog capture = hal::read_candump_log(capture_path);
  if (!capture.ok()) {
    std::fprintf(stderr, "lockstep_replay: %s: %s\n", capture_path, capture.error.c_str());
    return 1;
  }
  protocol::AesKey key{};
  try {
    key = hal::read_key_file(key_path);
  } catch (const hal::KeyFileError& e) {
    std::fprintf(stderr, "lockstep_replay: %s\n", e.what());
    return 1;
  }
  linux_port::RecordingBus sink;
  if (fixed_point) {
    replay<app::FixedScalar>(capture, key, sink);
  } else {
    replay<float>(capture, key, sink);
  }
  hal::CandumpWriter writer;
  if (!writer.open(out_path, "replay")) {
    std::fprintf(stderr, "lockstep_replay: cannot write %s\n", out_path);
    return 1;
  }
  for (const protocol::CanFrame& frame : sink.sent()) writer.write(hal::ReceivedFrame{frame, 0});
  if (!writer.close()) return 1;
  std::fprintf(stderr, "lockstep_replay: %zu frames of the capture, %zu sent by the %s controller\n",
               capture.frames.size(), sink.sent().size(), fixed_point ? "fixed-point" : "float");
  return 0;
}
