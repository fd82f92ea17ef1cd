// vs-arm: the simulated arm as a node of its own on the CAN bus — what a controller with a
// bus-only arm drives (vs-controller with "arm: bus_only", the Cortex-M image). It moves by the
// controller's authenticated CameraVelocity only, stops by its own command watchdog when the
// controller falls silent, and publishes its joints (ArmJointPosition), which vs-sim --can renders
// at. docs/hil.md, "An arm on the bus".
#include <poll.h>

#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "vservo/arm_node/arm_node.hpp"
#include "vservo/hal/argument_reader.hpp"
#include "vservo/hal/arm_parameters.hpp"
#include "vservo/hal/key_file.hpp"
#include "vservo/hal/posix_clock.hpp"
#include "vservo/hal/simulated_arm.hpp"
#include "vservo/hal/socketcan_bus.hpp"
#include "vservo/hal/stop_signal.hpp"
#include "vservo/hal/system_random_source.hpp"
#include "vservo/hal/tool_main.hpp"

using vservo::hal::ArgumentReader;
using vservo::hal::UsageError;

namespace {

constexpr const char* kUsage = R"(usage: vs-arm --key FILE [--can IFACE] [--mode free|lockstep] [options]

The simulated 6-DoF arm (hal/simulated_arm) as a node on a SocketCAN interface: it joins the
controller's CameraVelocity stream (ArmJoinRequest, answered by the controller with its session),
moves by the controller's authenticated camera velocities and nothing else, honours a stop from
anyone, stops by its own command watchdog (the parameters' command_timeout, 0.25 s for the Viper
850) when no command comes, starts again only from an authentic zero velocity, and publishes its
joint positions (ArmJointPosition). SIGINT or SIGTERM exits.

options:
  --can IFACE             CAN interface (default vcan0)
  --key FILE              the installation's bus key (32 hex digits); required
  --mode MODE             free: the arm integrates its command on the real clock (default);
                          lockstep: each command moves it one --period-ms and is answered at once
  --period-ms N           lockstep: the controller's period, 1..1000 ms (default 20)
  --step-ms N             free: how often the arm integrates and looks at the bus, 1..100 (default 2)
  --telemetry-ms N        free: how often it publishes its joints, 1..1000 (default 20); a slow line
                          (slcand on a serial port) carries fewer frames
  --rejoin-ms N           free: with no authentic command for this long it asks to join again,
                          1..10000 (default 500); longer than the controller's period
  --arm-parameters FILE   the arm (default: the built-in Viper 850, hal/simulated_arm/viper850.yaml)
  --home-deg Q1,...,Q6    where the arm starts, degrees (default: the parameters' home)
  --quiet                 no log lines on stderr
  -h, --help              this text

exit status: 0 stopped by a signal, 1 cannot start (interface, key, parameters), 2 bad usage.
)";

struct Options {
  std::string interface = "vcan0";
  std::string key_path;
  bool lockstep = false;
  int period_ms = 20;
  int step_ms = 2;
  int telemetry_ms = 20;
  int rejoin_ms = 500;
  std::string parameters_path;
  bool has_home = false;
  vservo::hal::Vector6d home_deg = vservo::hal::Vector6d::Zero();
  bool quiet = false;
};

UsageError not_six_numbers(const std::string& option, const std::string& text) {
  std::string message = option;
  message += ": expected six comma-separated numbers, got '";
  message += text;
  message += "'";
  return UsageError{message};
}

vservo::hal::Vector6d parse_six(const std::string& option, const std::string& text) {
  vservo::hal::Vector6d v;
  std::size_t at = 0;
  for (int k = 0; k < 6; ++k) {
    const std::size_t comma = text.find(',', at);
    const std::string item = text.substr(at, comma == std::string::npos ? std::string::npos : comma - at);
    char* end = nullptr;
    v(k) = std::strtod(item.c_str(), &end);
    if (item.empty() || end != item.c_str() + item.size() || !std::isfinite(v(k))) throw not_six_numbers(option, text);
    if ((comma == std::string::npos) != (k == 5)) throw not_six_numbers(option, text);
    at = comma + 1;
  }
  return v;
}

Options parse(int argc, char** argv) {
  Options o;
  ArgumentReader args(argc, argv);
  while (!args.done()) {
    const std::string arg = args.next();
    if (arg == "-h" || arg == "--help") {
      std::fputs(kUsage, stdout);
      std::exit(0);
    } else if (arg == "--can") {
      o.interface = args.value(arg);
    } else if (arg == "--key") {
      o.key_path = args.value(arg);
    } else if (arg == "--mode") {
      const std::string mode = args.value(arg);
      if (mode != "lockstep" && mode != "free") throw UsageError{"--mode: expected free or lockstep, got '" + mode + "'"};
      o.lockstep = mode == "lockstep";
    } else if (arg == "--period-ms") {
      o.period_ms = static_cast<int>(args.integer(arg, 1, 1000));
    } else if (arg == "--step-ms") {
      o.step_ms = static_cast<int>(args.integer(arg, 1, 100));
    } else if (arg == "--telemetry-ms") {
      o.telemetry_ms = static_cast<int>(args.integer(arg, 1, 1000));
    } else if (arg == "--rejoin-ms") {
      o.rejoin_ms = static_cast<int>(args.integer(arg, 1, 10000));
    } else if (arg == "--arm-parameters") {
      o.parameters_path = args.value(arg);
    } else if (arg == "--home-deg") {
      o.home_deg = parse_six(arg, args.value(arg));
      o.has_home = true;
    } else if (arg == "--quiet") {
      o.quiet = true;
    } else {
      throw UsageError{"unknown argument '" + arg + "'"};
    }
  }
  if (o.key_path.empty()) throw UsageError{"--key: the bus key is required (there is no default key)"};
  if (o.interface.empty()) throw UsageError{"--can: the interface name is empty"};
  return o;
}

// Waits until a frame arrives or `timeout_ms` passed (or a signal).
void wait_for_frames(int fd, int timeout_ms) {
  pollfd p{fd, POLLIN, 0};
  (void)::poll(&p, 1, timeout_ms);
}

void report(const vservo::arm_node::ArmNode& node) {
  const vservo::arm_node::ArmNodeCounters& c = node.counters();
  std::fprintf(stderr,
               "vs-arm: %" PRIu32 " commands, %d watchdog stops, %" PRIu32 " stops from the bus, %" PRIu32
               " motions refused while stopped, %" PRIu32 " arm refusals, %" PRIu32 " sessions joined, %" PRIu32
               " authentication failures\n",
               c.commands, node.arm().command_watchdog_stops(), c.stops, c.refused_while_stopped, c.arm_refusals,
               c.joins, c.rx.authentication_failures);
}

int run(const Options& o) {
  const vservo::hal::ArmParameters parameters =
      o.parameters_path.empty() ? vservo::hal::viper850_parameters() : vservo::hal::read_arm_parameters(o.parameters_path);
  const vservo::hal::Vector6d home = o.has_home ? vservo::hal::Vector6d(o.home_deg * (M_PI / 180.0)) : parameters.home;
  vservo::hal::SimulatedArm arm(parameters, home);
  vservo::arm_node::ArmNodeConfig config;
  config.key = vservo::hal::read_key_file(o.key_path);
  config.lockstep_period_s = o.lockstep ? o.period_ms * 1e-3 : 0.0;
  config.telemetry_period_us = static_cast<std::uint32_t>(o.telemetry_ms) * 1000U;
  config.rejoin_after_us = static_cast<std::uint32_t>(o.rejoin_ms) * 1000U;
  vservo::hal::SocketCanBus bus;
  if (!bus.open(o.interface)) throw std::runtime_error("cannot open CAN interface " + o.interface + ": " + bus.error());
  vservo::hal::SystemRandomSource random;
  vservo::hal::PosixClock clock;
  vservo::arm_node::ArmNode node(bus, arm, random, config);
  vservo::hal::install_stop_handlers();
  if (!o.quiet) std::fprintf(stderr, "vs-arm: on %s, %s\n", o.interface.c_str(), o.lockstep ? "lockstep" : "free-running");
  bool was_joined = false;
  int watchdog_stops = 0;
  while (!vservo::hal::stop_requested()) {
    wait_for_frames(bus.native_handle(), o.step_ms);
    node.step(clock.now_us());
    if (o.quiet) continue;
    if (node.joined() != was_joined) {
      was_joined = node.joined();
      std::fprintf(stderr, was_joined ? "vs-arm: joined session %08" PRIx32 "\n" : "vs-arm: left the session\n",
                   node.session());
    }
    if (arm.command_watchdog_stops() != watchdog_stops) {
      watchdog_stops = arm.command_watchdog_stops();
      std::fprintf(stderr, "vs-arm: stopped by its command watchdog (no command for %.2f s)\n",
                   parameters.command_timeout);
    }
  }
  report(node);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return vservo::hal::run_tool("vs-arm", [&] { return run(parse(argc, argv)); });
}
