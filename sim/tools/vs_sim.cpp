// vs-sim: one closed-loop experiment of a scenario file in simulation (SIL, one process,
// lockstep): the simulated tracker renders and measures, the real controller application servoes
// over the loopback CAN bus, the simulated arm moves. Writes the log, the plots and summary.json.
#include <cstdio>
#include <filesystem>
#include <functional>
#include <fstream>
#include <iostream>
#include <string>

#include <unistd.h>

#include "vservo/hal/argument_reader.hpp"
#include "vservo/hal/tool_main.hpp"
#include "vservo/host/opencv_log.hpp"
#include "vservo/sil/closed_loop.hpp"
#include "vservo/sil/run_log.hpp"
#include "vservo/sil/run_plots.hpp"
#include "vservo/sil/scenario_file.hpp"

using vservo::hal::DataError;
using vservo::hal::UsageError;

namespace {

using namespace vservo;

constexpr const char* kUsage = R"(usage: vs-sim SCENARIO.yaml [--out DIR] [options]

Runs the closed loop of a scenario (scenarios/*.yaml, docs/scenarios.md) in simulation: each
control period the camera image is rendered from the simulated arm's pose, its moments are sent
over a loopback CAN bus to the controller application, which commands the arm. Stops when the
controller reports convergence (or at a fault, or at the iteration limit).

Writes into DIR: log.csv (one line per iteration), summary.json, feature_errors.png,
camera_velocity.png, trajectory.png and the images desired.png, initial.png, final.png.

options:
  --out DIR             output folder, created if needed (default: sim-out/<scenario name>)
  --max-iterations N    override the scenario's run.max_iterations
  --no-plots            write only log.csv and summary.json
  --quiet               no progress line
  -h, --help            this text

exit status: 0 converged, 3 ran but did not converge (fault or iteration limit),
             1 bad scenario or I/O error (the message names the field or file), 2 bad usage.
)";

struct Options {
  std::string scenario;
  std::string out;
  int max_iterations = 0;
  bool plots = true;
  bool quiet = false;
};

Options parse(int argc, char** argv) {
  Options o;
  hal::ArgumentReader args(argc, argv);
  while (!args.done()) {
    const std::string arg = args.next();
    if (arg == "-h" || arg == "--help") {
      std::fputs(kUsage, stdout);
      std::exit(0);
    } else if (arg == "--out") {
      o.out = args.value(arg);
    } else if (arg == "--max-iterations") {
      o.max_iterations = static_cast<int>(args.integer(arg, 1, 10000000));
    } else if (arg == "--no-plots") {
      o.plots = false;
    } else if (arg == "--quiet") {
      o.quiet = true;
    } else if (!arg.empty() && arg[0] == '-') {
      throw UsageError{"unknown option '" + arg + "'"};
    } else if (o.scenario.empty()) {
      o.scenario = arg;
    } else {
      throw UsageError{"unexpected argument '" + arg + "'"};
    }
  }
  if (o.scenario.empty()) throw UsageError{"give a SCENARIO.yaml"};
  if (o.out.empty()) o.out = "sim-out/" + std::filesystem::path(o.scenario).stem().string();
  return o;
}

// One line, rewritten in place on a terminal, every 25th iteration otherwise.
class Progress {
 public:
  Progress(bool quiet, int max_iterations)
      : quiet_(quiet), terminal_(isatty(STDERR_FILENO) == 1), max_(max_iterations) {}
  void operator()(const sil::IterationRecord& r) const {
    if (quiet_ || (!terminal_ && r.iteration % 25 != 0)) return;
    std::fprintf(stderr, "%siteration %d/%d  |s-s*| %.2e  |v| %.3f m/s  |w| %.1f deg/s  error %.1f mm %.2f deg  %s%s",
                 terminal_ ? "\r" : "", r.iteration, max_, r.error_norm, r.velocity.head<3>().norm(),
                 r.velocity.tail<3>().norm() * 180.0 / M_PI, r.translation_error_m * 1e3,
                 r.rotation_error_rad * 180.0 / M_PI, protocol::to_string(r.state), terminal_ ? "\033[K" : "\n");
    (void)std::fflush(stderr);  // a progress line that does not show is no reason to stop
  }
  void finish() const {
    if (!quiet_ && terminal_) std::fputc('\n', stderr);
  }

 private:
  bool quiet_;
  bool terminal_;
  int max_;
};

void write_text(const std::string& path, const std::function<void(std::ostream&)>& body) {
  std::ofstream out(path);
  if (!out) throw DataError{path + ": cannot write"};
  body(out);
  if (!out) throw DataError{path + ": write failed"};
}

int run(const Options& o) {
  sil::Scenario scenario = sil::load_scenario(o.scenario);
  if (o.max_iterations > 0) scenario.run.max_iterations = o.max_iterations;
  std::error_code ec;
  std::filesystem::create_directories(o.out, ec);
  if (ec) throw DataError{o.out + ": cannot create the output folder: " + ec.message()};

  sil::ClosedLoop loop(scenario);
  if (!o.quiet) std::fprintf(stderr, "vs-sim: %s\n", scenario.name.c_str());
  Progress progress(o.quiet, scenario.run.max_iterations);
  loop.run([&](const sil::IterationRecord& r) { progress(r); });
  progress.finish();

  const std::filesystem::path dir(o.out);
  write_text((dir / "log.csv").string(),
             [&](std::ostream& out) { sil::write_run_csv(loop.records(), loop.feature_config(), out); });
  const sil::RunSummary summary = loop.summary();
  write_text((dir / "summary.json").string(), [&](std::ostream& out) { sil::write_summary_json(summary, out); });
  if (o.plots) sil::write_run_plots(loop, o.out);

  if (!o.quiet) {
    std::fprintf(stderr, "vs-sim: %s after %d iterations (%s): error %.3f mm, %.4f deg; peak %.3f m/s, %.1f deg/s\n",
                 summary.converged ? "converged" : "did not converge", summary.iterations, summary.stop_reason.c_str(),
                 summary.final_translation_error_mm, summary.final_rotation_error_deg,
                 summary.peak_translation_speed_m_s, summary.peak_rotation_speed_deg_s);
    std::fprintf(stderr, "vs-sim: log, summary.json%s in %s\n", o.plots ? " and plots" : "", o.out.c_str());
  }
  return summary.converged ? 0 : 3;
}

}  // namespace

int main(int argc, char** argv) {
  vservo::silence_opencv_log();
  return vservo::hal::run_tool("vs-sim", [&] { return run(parse(argc, argv)); });
}
