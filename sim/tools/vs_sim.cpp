// vs-sim: one closed-loop experiment of a scenario file in simulation: the simulated camera renders
// and the host's measurement measures, the real controller application servoes, the simulated arm
// moves — in one process over a loopback CAN bus (SIL, lockstep), or with --can against
// vs-controller over SocketCAN, the camera then rendered at the pose the controller's joint
// telemetry gives. Writes the log, the plots, summary.json and the scenario's tracker settings.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include <unistd.h>

#include "vservo/hal/argument_reader.hpp"
#include "vservo/hal/tool_main.hpp"
#include "vservo/host/opencv_log.hpp"
#include "vservo/process/socketcan_connection.hpp"
#include "vservo/process/tracker_settings.hpp"
#include "vservo/runner/pose_overlay.hpp"
#include "vservo/runner/run_outputs.hpp"
#include "vservo/sil/closed_loop.hpp"
#include "vservo/sil/scenario_file.hpp"
#include "vservo/sil/scenario_measurement.hpp"
#include "vservo/sil/scenario_pictures.hpp"
#include "vservo/sil/telemetry_camera_pose.hpp"
#include "vservo/tracker/cao_model.hpp"
#include "vservo/tracker/pose_file.hpp"

using vservo::hal::DataError;
using vservo::hal::UsageError;

namespace {

using namespace vservo;

constexpr const char* kUsage = R"(usage: vs-sim SCENARIO.yaml [--out DIR] [--scalar double|float|fixed] [--can IFACE [--mode lockstep|free]] [options]

Runs the closed loop of a scenario (scenarios/*.yaml, docs/scenarios.md) in simulation: each
control period the camera image is rendered from the simulated arm's pose, its moments are sent
over a loopback CAN bus to the controller application, which commands the arm. Stops when the
controller reports convergence (or at a fault, or at the iteration limit). A pose scenario
(measurement: pose, paper §3) renders a textured 3D model over clutter instead, tracks its pose with
the model-based edge tracker and sends that (ObjectPose) to the controller's 2½D servo.

With --can the controller is vs-controller on a SocketCAN interface (its simulated arm, docs/hil.md):
the image is rendered at the camera pose its joint-state telemetry gives, and the measurements go
over that bus, in lockstep (one image per controller step) or free-running on the real clock.

Writes into DIR: log.csv (one line per iteration), summary.json, feature_errors.png (in one process),
camera_velocity.png, trajectory.png, the images desired.png, initial.png, final.png; for a pose
scenario also pose_translation.png, pose_rotation.png, overlay.avi and overlay_strip.png (the
model at the measured pose in green, at the desired pose in blue); and tracker.yaml, the
scenario's tracker settings for vs-tracker on real images (a dense-moment or pose scenario; a pose
scenario's model.cao, initial.pos and desired.pos beside it).

options:
  --out DIR             output folder, created if needed (default: sim-out/<scenario name>)
  --max-iterations N    override the scenario's run.max_iterations
  --scalar S            the in-process controller computes in double, float or fixed (Q11.20, the
                        image of cores without an FPU); overrides the scenario's
                        run.controller_scalar (default double); not with --can
  --no-plots            write only log.csv, summary.json and tracker.yaml
  --quiet               no progress line
  --can IFACE           run against vs-controller on this CAN interface
  --mode MODE           with --can: lockstep (default) or free
  --rate HZ             with --can --mode free: image rate (default: one per control period)
  --watchdog-periods N  with --can: measurement watchdog told to the controller (default 3)
  --timeout S           with --can: how long to wait for the controller (default 10 s)
  --key FILE            with --can: the installation's bus key, the controller's too (required)
  -h, --help            this text

exit status: 0 converged, 3 ran but did not converge (fault or iteration limit),
             1 bad scenario or I/O error (the message names the field or file), 2 bad usage.
)";

struct Options {
  std::string scenario;
  std::string out;
  int max_iterations = 0;
  std::optional<sil::ControllerScalar> scalar;
  bool plots = true;
  bool quiet = false;
  bool over_can = false;
  process::SocketCanOptions bus;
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
    } else if (arg == "--scalar") {
      const std::string name = args.value(arg);
      o.scalar = sil::controller_scalar_named(name);
      if (!o.scalar) throw UsageError{"--scalar: '" + name + "' is none of double, float, fixed"};
    } else if (arg == "--no-plots") {
      o.plots = false;
    } else if (arg == "--quiet") {
      o.quiet = true;
    } else if (process::read_socketcan_option(args, arg, o.bus)) {
      o.over_can = o.over_can || arg == "--can";
    } else if (!arg.empty() && arg[0] == '-') {
      throw UsageError{"unknown option '" + arg + "'"};
    } else if (o.scenario.empty()) {
      o.scenario = arg;
    } else {
      throw UsageError{"unexpected argument '" + arg + "'"};
    }
  }
  if (o.scenario.empty()) throw UsageError{"give a SCENARIO.yaml"};
  if (o.scalar && o.over_can) throw UsageError{"--scalar: with --can the controller is vs-controller, in its own scalar"};
  if (o.out.empty()) o.out = "sim-out/" + std::filesystem::path(o.scenario).stem().string();
  o.bus.quiet = o.quiet;
  o.bus.log_name = "vs-sim";
  return o;
}

// One line, rewritten in place on a terminal, every 25th iteration otherwise.
class Progress {
 public:
  Progress(bool quiet, int max_iterations)
      : quiet_(quiet), terminal_(isatty(STDERR_FILENO) == 1), max_(max_iterations) {}
  void operator()(const runner::IterationRecord& r) const {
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

std::string write_text(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string path = (std::filesystem::path(dir) / name).string();
  std::ofstream out(path);
  out << text;
  if (!out) throw DataError{path + ": cannot write"};
  return name;
}

// A pose scenario's files for vs-tracker: the model, and the initial and desired poses.
process::PoseTrackingFiles write_pose_files(const sil::Scenario& scenario, const std::string& dir) {
  process::PoseTrackingFiles files;
  files.model = write_text(dir, "model.cao", tracker::to_cao_text(sil::scenario_cao_model(scenario)));
  files.initial_pose = write_text(dir, "initial.pos", tracker::to_pose_text(scenario.initial_pose));
  files.desired_pose = write_text(dir, "desired.pos", tracker::to_pose_text(scenario.desired_pose));
  return files;
}

// The scenario's tracker settings, as vs-tracker reads them: what to run on real images after
// trying a setup in simulation.
void write_tracker_settings(const sil::Scenario& scenario, const std::string& dir) {
  if (scenario.measurement == sil::MeasurementKind::points) return;
  process::TrackerSettings t;
  t.camera = scenario.tracker_camera;
  t.binarization = scenario.binarization;
  if (scenario.measurement == sil::MeasurementKind::tracked_points) {
    t.measurement = process::TrackerMeasurement::tracked_points;
    t.tracked_points = scenario.tracked_points;
  }
  if (scenario.measurement == sil::MeasurementKind::pose) {
    t.measurement = process::TrackerMeasurement::pose;
    t.pose = write_pose_files(scenario, dir);
    t.pose.parameters = scenario.model.tracker_parameters;
  }
  t.controller = scenario.controller;
  t.controller.desired_depth = scenario.told_desired_depth();
  t.run = scenario.run;
  const std::string path = (std::filesystem::path(dir) / "tracker.yaml").string();
  std::ofstream out(path);
  process::write_tracker_settings(t, "vs-tracker settings of the scenario " + scenario.name + " (" + scenario.source + ")", out);
  if (!out) throw DataError{path + ": cannot write"};
}

void report(const Options& o, const runner::RunSummary& summary) {
  if (o.quiet) return;
  std::fprintf(stderr, "vs-sim: %s after %d iterations (%s): error %.3f mm, %.4f deg; peak %.3f m/s, %.1f deg/s\n",
               summary.converged ? "converged" : "did not converge", summary.iterations, summary.stop_reason.c_str(),
               summary.final_translation_error_mm, summary.final_rotation_error_deg, summary.peak_translation_speed_m_s,
               summary.peak_rotation_speed_deg_s);
  std::fprintf(stderr, "vs-sim: log, summary.json%s in %s\n", o.plots ? " and plots" : "", o.out.c_str());
}

// The overlay video and strip of a pose run (none for moments, or without plots).
std::optional<runner::PoseOverlay> pose_overlay(const Options& o, const sil::Scenario& scenario) {
  if (scenario.measurement != sil::MeasurementKind::pose || !o.plots) return std::nullopt;
  return std::optional<runner::PoseOverlay>(std::in_place, sil::scenario_cao_model(scenario), scenario.tracker_camera,
                                            scenario.desired_pose, o.out, 1000.0 / scenario.controller.period_ms);
}

// The overlay as the run loop's frame observer.
runner::RunLoop::FrameObserver overlay_observer(runner::PoseOverlay& overlay) {
  return [&overlay](const source::Frame& f, const measurement::Observation& obs, const runner::IterationRecord& r) {
    overlay.observe(f, obs, r);
  };
}

// In one process: the SIL closed loop.
int run_in_process(const Options& o, const sil::Scenario& scenario) {
  sil::ClosedLoop loop(scenario);
  std::optional<runner::PoseOverlay> overlay = pose_overlay(o, scenario);
  if (overlay) loop.set_frame_observer(overlay_observer(*overlay));
  if (!o.quiet) std::fprintf(stderr, "vs-sim: %s\n", scenario.name.c_str());
  Progress progress(o.quiet, scenario.run.max_iterations);
  loop.run([&](const runner::IterationRecord& r) { progress(r); });
  progress.finish();
  if (overlay) overlay->finish();
  const runner::RunSummary summary = loop.summary();
  runner::write_run_outputs(o.out, loop.records(), summary, loop.pictures(), o.plots);
  report(o, summary);
  return summary.converged ? 0 : 3;
}

// Against vs-controller over SocketCAN: the camera at the pose the joint telemetry gives.
int run_over_can(const Options& o, const sil::Scenario& scenario) {
  process::SocketCanOptions bus = o.bus;
  bus.frame_period_s = o.bus.rate_hz > 0.0 ? 1.0 / o.bus.rate_hz : scenario.controller.period_ms * 1e-3;
  process::SocketCanConnection controller(bus);
  sil::TelemetryCameraPose pose(scenario, controller.link());
  const std::unique_ptr<sil::ScenarioCamera> camera = sil::scenario_camera(scenario, [&pose] { return pose(); });
  const std::unique_ptr<measurement::Measurement> measurement = sil::scenario_measurement(scenario, *camera);
  sil::DesiredImages desired_images(*camera, scenario.desired_pose);
  const runner::TaughtReference desired = runner::teach_desired(
      *sil::reference_measurement(scenario, *camera, *measurement), desired_images, scenario.desired_frames);
  if (desired.min_visible_fraction.value_or(1.0) < 0.999) {
    throw DataError{"the object is not entirely in the scenario's desired image"};
  }
  controller.start(scenario.controller, scenario.told_desired_depth(), desired.observation);
  runner::RunLoopSettings settings;
  settings.run = scenario.run;
  settings.period_s = scenario.controller.period_ms * 1e-3;
  settings.desired_cMo = scenario.desired_pose;
  runner::RunLoop loop(*camera, *measurement, controller, settings);
  std::optional<runner::PoseOverlay> overlay = pose_overlay(o, scenario);
  if (overlay) loop.set_frame_observer(overlay_observer(*overlay));
  Progress progress(o.quiet, scenario.run.max_iterations);
  loop.run([&](const runner::IterationRecord& r) { progress(r); });
  progress.finish();
  if (overlay) overlay->finish();
  const runner::RunSummary summary = loop.summary(scenario.name);
  const Pose<double> final_cMo = loop.records().empty() ? scenario.initial_pose : loop.records().back().cMo;
  const bool pose_features = scenario.measurement == sil::MeasurementKind::pose ||
                             scenario.controller.moment_law == runner::MomentLawChoice::plane_pose;
  const runner::FeatureNames names = pose_features ? runner::pose_feature_names() : runner::moment_feature_names();
  const runner::RunPictures pictures = sil::scenario_pictures(scenario, *camera, loop.records(), names, final_cMo);
  runner::write_run_outputs(o.out, loop.records(), summary, pictures, o.plots);
  report(o, summary);
  return summary.converged ? 0 : 3;
}

int run(const Options& o) {
  sil::Scenario scenario = sil::load_scenario(o.scenario);
  std::error_code ec;
  std::filesystem::create_directories(o.out, ec);
  if (ec) throw DataError{o.out + ": cannot create the output folder: " + ec.message()};
  // The scenario's own settings, not this run's overrides: what a real run of it should use.
  write_tracker_settings(scenario, o.out);
  if (o.max_iterations > 0) scenario.run.max_iterations = o.max_iterations;
  if (o.scalar) scenario.controller_scalar = *o.scalar;
  if (o.over_can && scenario.controller_scalar != sil::ControllerScalar::double_precision) {
    throw DataError{o.scenario + ": run.controller_scalar: vs-controller computes in its own scalar; run it in one process"};
  }
  if (o.over_can && scenario.arm.home_at == sil::ArmHome::at_desired) {
    throw DataError{o.scenario + ": arm.home_at desired: vs-controller's arm starts at its own home; run it in one process"};
  }
  return o.over_can ? run_over_can(o, scenario) : run_in_process(o, scenario);
}

}  // namespace

int main(int argc, char** argv) {
  vservo::silence_opencv_log();
  return vservo::hal::run_tool("vs-sim", [&] { return run(parse(argc, argv)); });
}
