// vs-controller: the controller firmware as a Linux process: SocketCAN bus, the simulated or a
// bus-only arm, lockstep or free-running time, its installation in its own configuration file.
// The tracker (vs-tracker) configures, enables and feeds it over the bus; this process only
// servoes, publishes and supervises.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "vservo/hal/argument_reader.hpp"
#include "vservo/hal/tool_main.hpp"
#include "vservo/ports/linux/controller_process.hpp"

using vservo::hal::ArgumentReader;
using vservo::hal::UsageError;
using vservo::linux_port::ControllerProcessOptions;
using vservo::linux_port::TimeMode;

namespace {

constexpr const char* kUsage = R"(usage: vs-controller [--can IFACE] [--mode lockstep|free] [--config FILE] [options]

The controller application (firmware/app) on Linux: it listens on a SocketCAN interface for the
tracker's settings, commands and measurements, servoes the arm and publishes its velocity, joint
state, heartbeat and counters (docs/protocol.md). Motion starts only when the tracker sends
enable; SIGINT or SIGTERM stops the arm and exits. What moves the arm must be authenticated with
the installation's bus key (docs/protocol.md, "Authentication"); a stop is honoured from anyone.

options:
  --can IFACE          CAN interface (default vcan0)
  --mode MODE          lockstep: one step per tracker image, simulated time (default);
                       free: one step per period on the real clock
  --config FILE        the controller's configuration (YAML; docs/controller.md, example
                       firmware/ports/linux/sitl.yaml): period, arm (simulated or bus_only), the
                       arm's parameter file and home, joint limits, watchdog, E2E tolerance;
                       default: the simulated Viper 850 at its ready configuration, 20 ms
  --key FILE           the installation's bus key (32 hex digits; overrides the configuration's
                       key_file); there is no default: without a key the controller does not start
  --period-ms N        control period, 1..1000 ms (overrides the configuration's)
  --max-steps N        exit after N steps (default: run until stopped)
  --idle-timeout S     lockstep: exit when nothing arrives for S seconds (default: wait forever)
  --log FILE           CSV of every step: state, fault, error norm, velocity, joints
  --replay CAPTURE     no bus: replay a candump -l capture of a lockstep run into the controller
                       (same --config) and check that it sends exactly the captured frames
  --quiet              no log lines on stderr
  -h, --help           this text

exit status: 0 stopped by a signal or a limit (replay: identical frames), 1 cannot start
             (interface, configuration, key, log file, capture), 2 bad usage, 3 replay: frames differ.
)";

ControllerProcessOptions parse(int argc, char** argv) {
  ControllerProcessOptions o;
  ArgumentReader args(argc, argv);
  while (!args.done()) {
    const std::string arg = args.next();
    if (arg == "-h" || arg == "--help") {
      std::fputs(kUsage, stdout);
      std::exit(0);
    } else if (arg == "--can") {
      o.interface = args.value(arg);
    } else if (arg == "--mode") {
      const std::string mode = args.value(arg);
      if (mode != "lockstep" && mode != "free") throw UsageError{"--mode: expected lockstep or free, got '" + mode + "'"};
      o.mode = mode == "lockstep" ? TimeMode::lockstep : TimeMode::free_running;
    } else if (arg == "--config") {
      o.config = args.value(arg);
    } else if (arg == "--key") {
      o.key_path = args.value(arg);
    } else if (arg == "--period-ms") {
      o.period_ms = static_cast<int>(args.integer(arg, 1, 1000));
    } else if (arg == "--max-steps") {
      o.max_steps = static_cast<std::uint64_t>(args.integer(arg, 1, 1000000000L));
    } else if (arg == "--idle-timeout") {
      o.idle_timeout_s = args.number(arg, 0.0, 1e6);
    } else if (arg == "--log") {
      o.log_path = args.value(arg);
    } else if (arg == "--replay") {
      o.replay = args.value(arg);
    } else if (arg == "--quiet") {
      o.quiet = true;
    } else {
      throw UsageError{"unknown argument '" + arg + "'"};
    }
  }
  if (o.interface.empty()) throw UsageError{"--can: the interface name is empty"};
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  return vservo::hal::run_tool("vs-controller", [&] {
    vservo::linux_port::ControllerProcess process(parse(argc, argv));
    return process.run();
  });
}
