// vs-basin: the basin of convergence of the moment servo. Runs a scenario's closed loop (the SIL
// path of vs-sim: rendering, moments, the controller application, the simulated arm) from N seeded
// random camera starts, or through the 16 calibration errors of paper §2.2.2, in parallel worker
// processes, and reports the success rate, the failure causes and the median iterations as JSON,
// with a picture of which starts succeeded.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <unistd.h>

#include "vservo/hal/argument_reader.hpp"
#include "vservo/hal/tool_main.hpp"
#include "vservo/host/json_writer.hpp"
#include "vservo/host/opencv_log.hpp"
#include "vservo/plot/png_file.hpp"
#include "vservo/sil/basin_picture.hpp"
#include "vservo/sil/forked_runs.hpp"
#include "vservo/sil/scenario_file.hpp"
#include "vservo/sil/start_distribution.hpp"
#include "vservo/sim/planar_shapes.hpp"

using vservo::hal::DataError;
using vservo::hal::UsageError;

namespace {

using namespace vservo;

constexpr double kDegree = M_PI / 180.0;

constexpr const char* kUsage = R"(usage: vs-basin SCENARIO.yaml [--starts N] [--seed S] [--jobs J] [--out DIR] [options]

Runs the closed loop of a moment scenario (measurement dense or points, docs/scenarios.md) from
N random camera starts, each in the same one-process simulation as vs-sim, in J worker processes,
and reports per start and in total whether the camera ended at the desired pose (within 3 mm and
0.3 deg, measured on the simulated arm, without a fault) and otherwise why not. The desired pose
is the scenario's.

A start: the camera looks at a point drawn uniformly in a disc around the object origin on the
object plane, its optical axis tilted from the plane normal by a tilt uniform in [0, tilt-max]
toward a uniform azimuth, rolled about the optical axis uniformly in [-roll-max, roll-max], at a
distance uniform in [distance-min, distance-max] from that point; a draw that does not show the
whole object margin px inside the image is drawn again (docs/benchmarks.md, "Basin of
convergence", gives the frames).

options:
  --starts N                  random starts (default 20)
  --seed S                    seed of the starts (default 1); start k of a seed is always the same
  --jobs J                    worker processes (default 2)
  --out DIR                   write DIR/basin.json and the picture DIR/basin.png (default: the
                              JSON on stdout, no picture)
  --shape NAME                replace the scenario's object: complex, lbracket, hexagon, triangle,
                              quadrilateral, near_symmetric, arrow, pentagon (sim/planar_shapes.hpp),
                              rectangle, ellipse (the scenario file's default sizes); a points
                              scenario then tracks the new polygon's vertices
  --defaults                  the controller's default settings instead of the scenario's
                              controller section (its period_ms kept)
  --arm-home WHERE             start or desired: the arm's home configuration holds the camera at
                              the start, or at the desired pose with the arm moved to each start
                              by inverse kinematics (arm.home_at, docs/scenarios.md); default:
                              desired for random starts, the scenario's own for the sweep
  --max-iterations N          override the scenario's run.max_iterations
  --look-at-radius M          of the look-at disc (default 0.03 m)
  --tilt-max DEG              (default 30)
  --roll-max DEG              (default 60)
  --distance-min M            (default 0.42)
  --distance-max M            (default 0.65)
  --margin PX                 of the object from the image border at the start (default 5)
  --translation-tolerance MM  success radius (default 3)
  --rotation-tolerance DEG    success angle (default 0.3)
  --tracker-camera-scale F    the tracker's focal lengths: the true camera's times F
  --tracker-principal-offset DU,DV
                              the tracker's principal point: the true camera's plus (DU, DV) px
  --desired-depth Z           the depth Z* the controller is told (m)
  --calibration-sweep         instead of random starts: the scenario's own initial pose under the 16
                              calibration errors of paper 2.2.2, focal x0.75 and x1.25 times the
                              principal point shifts (+-20, +-20), (+-20, 0), (0, +-20) px, with
                              Z* told --desired-depth (default 0.8 m); the picture is per focal
                              scale over the shift
  --scalar S                  the in-process controller computes in double, float or fixed (Q11.20,
                              the image of cores without an FPU); overrides the scenario's
                              run.controller_scalar (default double). The fixed-point controller
                              serves the decoupled law only: not with a plane-pose scenario nor
                              with --defaults, whose law that is
  --quiet                     no progress line
  -h, --help                  this text

exit status: 0 the runs completed (whatever their success rate), 1 bad scenario or I/O error,
             2 bad usage.
)";

struct Options {
  std::string scenario;
  std::string out;
  int starts = 20;
  std::uint64_t seed = 1;
  int jobs = 2;
  std::string shape;
  bool defaults = false;
  std::string arm_home;  // empty: desired for random starts, the scenario's for the sweep
  int max_iterations = 0;
  sil::StartDistribution distribution;
  sil::StartTolerance tolerance;
  double tracker_scale = 0.0;  // 0: the scenario's tracker camera
  bool has_principal_offset = false;
  double offset_u = 0.0, offset_v = 0.0;
  double desired_depth = 0.0;  // 0: the scenario's
  std::optional<sil::ControllerScalar> scalar;  // none: the scenario's
  bool sweep = false;
  bool quiet = false;
};

// A value in [0, high]: tilts and rolls of zero are a valid degenerate distribution.
double non_negative(hal::ArgumentReader& args, const std::string& option, double high) {
  const double x = args.number(option, -1.0, high);
  if (x < 0.0) throw UsageError{option + ": expected a number in [0, " + std::to_string(high) + "]"};
  return x;
}

void read_offset(hal::ArgumentReader& args, const std::string& option, Options& o) {
  const std::string text = args.value(option);
  std::istringstream in(text);
  char comma = 0;
  in >> o.offset_u >> comma >> o.offset_v;
  if (!in || comma != ',' || !in.eof() || std::abs(o.offset_u) > 1000.0 || std::abs(o.offset_v) > 1000.0) {
    throw UsageError{option + ": expected DU,DV in pixels (each within +-1000), got '" + text + "'"};
  }
  o.has_principal_offset = true;
}

bool read_distribution(hal::ArgumentReader& args, const std::string& arg, sil::StartDistribution& d) {
  if (arg == "--look-at-radius") {
    d.look_at_radius = non_negative(args, arg, 1.0);
  } else if (arg == "--tilt-max") {
    d.tilt_max_deg = non_negative(args, arg, 80.0);
  } else if (arg == "--roll-max") {
    d.roll_max_deg = non_negative(args, arg, 180.0);
  } else if (arg == "--distance-min") {
    d.distance_min = args.number(arg, 0.0, 10.0);
  } else if (arg == "--distance-max") {
    d.distance_max = args.number(arg, 0.0, 10.0);
  } else if (arg == "--margin") {
    d.margin_px = non_negative(args, arg, 1000.0);
  } else {
    return false;
  }
  return true;
}

bool read_calibration(hal::ArgumentReader& args, const std::string& arg, Options& o) {
  if (arg == "--tracker-camera-scale") {
    o.tracker_scale = args.number(arg, 0.0, 10.0);
  } else if (arg == "--tracker-principal-offset") {
    read_offset(args, arg, o);
  } else if (arg == "--desired-depth") {
    o.desired_depth = args.number(arg, 0.0, 100.0);
  } else if (arg == "--calibration-sweep") {
    o.sweep = true;
  } else {
    return false;
  }
  return true;
}

bool read_run_option(hal::ArgumentReader& args, const std::string& arg, Options& o) {
  if (arg == "--starts") {
    o.starts = static_cast<int>(args.integer(arg, 1, 1000000));
  } else if (arg == "--seed") {
    o.seed = static_cast<std::uint64_t>(args.integer(arg, 0, 2147483647));
  } else if (arg == "--jobs") {
    o.jobs = static_cast<int>(args.integer(arg, 1, 256));
  } else if (arg == "--out") {
    o.out = args.value(arg);
  } else if (arg == "--shape") {
    o.shape = args.value(arg);
  } else if (arg == "--defaults") {
    o.defaults = true;
  } else if (arg == "--arm-home") {
    o.arm_home = args.value(arg);
    if (o.arm_home != "start" && o.arm_home != "desired") {
      throw UsageError{"--arm-home: '" + o.arm_home + "': expected start or desired"};
    }
  } else if (arg == "--max-iterations") {
    o.max_iterations = static_cast<int>(args.integer(arg, 1, 10000000));
  } else if (arg == "--translation-tolerance") {
    o.tolerance.translation_m = args.number(arg, 0.0, 1000.0) * 1e-3;
  } else if (arg == "--rotation-tolerance") {
    o.tolerance.rotation_deg = args.number(arg, 0.0, 180.0);
  } else if (arg == "--scalar") {
    const std::string name = args.value(arg);
    o.scalar = sil::controller_scalar_named(name);
    if (!o.scalar) throw UsageError{"--scalar: '" + name + "' is none of double, float, fixed"};
  } else if (arg == "--quiet") {
    o.quiet = true;
  } else {
    return false;
  }
  return true;
}

void check(const Options& o) {
  if (o.scenario.empty()) throw UsageError{"give a SCENARIO.yaml"};
  if (!(o.distribution.distance_min <= o.distribution.distance_max)) {
    throw UsageError{"--distance-min must not exceed --distance-max"};
  }
  if (o.sweep && (o.tracker_scale > 0.0 || o.has_principal_offset)) {
    throw UsageError{"--calibration-sweep sets the tracker camera itself: no --tracker-camera-scale or "
                     "--tracker-principal-offset with it"};
  }
}

Options parse(int argc, char** argv) {
  Options o;
  hal::ArgumentReader args(argc, argv);
  while (!args.done()) {
    const std::string arg = args.next();
    if (arg == "-h" || arg == "--help") {
      std::fputs(kUsage, stdout);
      std::exit(0);
    } else if (read_run_option(args, arg, o) || read_distribution(args, arg, o.distribution) ||
               read_calibration(args, arg, o)) {
      continue;
    } else if (!arg.empty() && arg[0] == '-') {
      throw UsageError{"unknown option '" + arg + "'"};
    } else if (o.scenario.empty()) {
      o.scenario = arg;
    } else {
      throw UsageError{"unexpected argument '" + arg + "'"};
    }
  }
  check(o);
  return o;
}

// --- the scenario as the benchmark runs it -------------------------------------------------------

std::vector<std::string> shape_names() {
  const std::vector<sim::NamedShape> catalogue = sim::shape_catalogue();
  std::vector<std::string> names(catalogue.size());
  std::transform(catalogue.begin(), catalogue.end(), names.begin(), [](const sim::NamedShape& s) { return s.name; });
  names.emplace_back("rectangle");
  names.emplace_back("ellipse");
  return names;
}

void set_shape(sil::Scenario& s, const std::string& name) {
  s.points.points.clear();  // a points scenario tracks the new object's vertices
  if (name == "complex") {
    s.object.shape = sil::ShapeKind::complex;
    return;
  }
  if (name == "rectangle" || name == "ellipse") {
    s.object.shape = name == "rectangle" ? sil::ShapeKind::rectangle : sil::ShapeKind::ellipse;
    return;
  }
  for (const sim::NamedShape& shape : sim::shape_catalogue()) {
    if (shape.name != name) continue;
    s.object.shape = sil::ShapeKind::polygon;
    s.object.vertices = shape.ring;
    return;
  }
  std::string known;
  for (const std::string& n : shape_names()) known += (known.empty() ? "" : ", ") + n;
  throw UsageError{"--shape: unknown shape '" + name + "' (known: " + known + ")"};
}

void set_tracker_camera(sil::Scenario& s, double focal_scale, double offset_u, double offset_v) {
  s.tracker_camera.px = s.camera.px * focal_scale;
  s.tracker_camera.py = s.camera.py * focal_scale;
  s.tracker_camera.u0 = s.camera.u0 + offset_u;
  s.tracker_camera.v0 = s.camera.v0 + offset_v;
}

sil::Scenario base_scenario(const Options& o) {
  sil::Scenario s = sil::load_scenario(o.scenario);
  if (s.measurement == sil::MeasurementKind::pose) {
    throw DataError{o.scenario + ": measurement: vs-basin runs the moment servo (dense or points), not pose"};
  }
  if (!o.shape.empty()) set_shape(s, o.shape);
  if (o.defaults) {
    runner::ServoSettings defaults;
    defaults.period_ms = s.controller.period_ms;
    s.controller = defaults;
  }
  if (o.arm_home == "start") s.arm.home_at = sil::ArmHome::at_start;
  if (o.arm_home == "desired" || (o.arm_home.empty() && !o.sweep)) {
    s.arm.home_at = sil::ArmHome::at_desired;
    if (!s.arm.has_home && s.arm.parameters == "viper850") {
      // The Viper 850's teach configuration for the desired pose: the camera 0.55 m above the table
      // looking 33° back toward the base, the arm folded so that every start of the default
      // distribution (and 97 % of tilts to 45° with rolls to ±180°) is reachable by inverse
      // kinematics with the smallest Jacobian singular value ≥ 0.02 (docs/benchmarks.md, "Basin of
      // convergence"). The ready configuration holds the desired pose with the arm near-extended:
      // starts farther than 0.5 m are out of reach and nearer ones end at the elbow singularity.
      s.arm.has_home = true;
      s.arm.home_deg << 0.0, -100.0, 220.0, 0.0, 90.0, 0.0;
    }
  }
  if (o.max_iterations > 0) s.run.max_iterations = o.max_iterations;
  if (o.tracker_scale > 0.0) {
    set_tracker_camera(s, o.tracker_scale, s.tracker_camera.u0 - s.camera.u0, s.tracker_camera.v0 - s.camera.v0);
  }
  if (o.has_principal_offset) set_tracker_camera(s, s.tracker_camera.px / s.camera.px, o.offset_u, o.offset_v);
  if (o.desired_depth > 0.0) s.controller.desired_depth = o.desired_depth;
  if (o.scalar) s.controller_scalar = *o.scalar;
  // Refused here, once, rather than by every worker's closed loop.
  if (s.controller_scalar == sil::ControllerScalar::fixed_point &&
      s.controller.moment_law == runner::MomentLawChoice::plane_pose) {
    throw DataError{o.scenario + ": the fixed-point controller does not implement the plane-pose moment law" +
                    std::string(o.defaults ? " (the defaults' law, --defaults)" : " (controller.moment_law)") +
                    ": give a decoupled scenario, or --scalar double or float"};
  }
  return s;
}

// --- the runs --------------------------------------------------------------------------------

// One run of the benchmark: its scenario and what it varies.
struct Run {
  sil::Scenario scenario;
  sil::CameraStart start;  // random starts
  double focal_scale = 1.0;  // calibration sweep
  double shift_u = 0.0, shift_v = 0.0;
};

std::vector<Run> random_starts(const sil::Scenario& base, const Options& o) {
  const sil::ObjectInView in_view(base);
  std::vector<Run> runs;
  for (int k = 0; k < o.starts; ++k) {
    Run r{base, sil::draw_start(in_view, o.distribution, o.seed, k)};
    r.scenario.initial_pose = r.start.cMo;
    r.scenario.name = base.name + ", start " + std::to_string(k);
    runs.push_back(std::move(r));
  }
  return runs;
}

// Paper §2.2.2's errors: focal ×0.75 and ×1.25, each with the 8 principal-point shifts.
std::vector<Run> calibration_sweep(const sil::Scenario& base, const Options& o) {
  const double shifts[8][2] = {{20, 20}, {20, -20}, {-20, 20}, {-20, -20}, {20, 0}, {-20, 0}, {0, 20}, {0, -20}};
  std::vector<Run> runs;
  for (const double focal : {0.75, 1.25}) {
    for (const auto& shift : shifts) {
      Run r{base, {}, focal, shift[0], shift[1]};
      set_tracker_camera(r.scenario, focal, shift[0], shift[1]);
      r.scenario.controller.desired_depth = o.desired_depth > 0.0 ? o.desired_depth : 0.8;
      r.start.index = static_cast<int>(runs.size());
      r.start.cMo = base.initial_pose;
      runs.push_back(std::move(r));
    }
  }
  return runs;
}

class Progress {
 public:
  Progress(bool quiet, std::size_t total) : quiet_(quiet), terminal_(isatty(STDERR_FILENO) == 1), total_(total) {}
  void operator()(int index, const sil::StartOutcome& o, int done) {
    if (o.success) ++successes_;
    if (quiet_) return;
    std::fprintf(stderr, "%svs-basin: %d/%zu runs, %d succeeded (run %d: %s, %d iterations, %.1f s)%s",
                 terminal_ ? "\r" : "", done, total_, successes_, index, o.success ? "success" : o.cause.c_str(),
                 o.iterations, o.wall_s, terminal_ ? "\033[K" : "\n");
    (void)std::fflush(stderr);
  }
  void finish() const {
    if (!quiet_ && terminal_) std::fputc('\n', stderr);
  }

 private:
  bool quiet_;
  bool terminal_;
  std::size_t total_;
  int successes_ = 0;
};

// --- the report --------------------------------------------------------------------------------

// The iterations a success took: until the true camera stayed within the tolerance (the
// controller's convergence report may come later, or never when its threshold is below the noise).
int iterations_to_success(const sil::StartOutcome& o) { return o.settled_at >= 0 ? o.settled_at : o.iterations; }

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

void write_pose(JsonWriter& json, const Pose<double>& cMo) {
  const Eigen::Vector3d t = cMo.translation();
  const Eigen::Vector3d tu = theta_u(Eigen::Matrix3d(cMo.linear())) / kDegree;
  json.begin_array();
  for (int k = 0; k < 3; ++k) json.value(t(k));
  for (int k = 0; k < 3; ++k) json.value(tu(k));
  json.end_array();
}

void write_settings(JsonWriter& json, const Options& o, const sil::Scenario& base) {
  json.key("tool").value("vs-basin");
  json.key("scenario").value(base.name);
  json.key("scenario_file").value(o.scenario);
  json.key("shape").value(o.shape.empty() ? "scenario" : o.shape);
  json.key("measurement").value(base.measurement == sil::MeasurementKind::dense    ? "dense"
                                : base.measurement == sil::MeasurementKind::points ? "points"
                                                                                   : "tracked_points");
  json.key("controller").value(o.defaults ? "defaults" : "scenario");
  json.key("controller_scalar").value(sil::to_string(base.controller_scalar));
  json.key("mode").value(o.sweep ? "calibration_sweep" : "random_starts");
  json.key("arm_home").value(base.arm.home_at == sil::ArmHome::at_desired ? "desired" : "start");
  json.key("max_iterations").value(base.run.max_iterations);
  json.key("desired_pose");
  write_pose(json, base.desired_pose);
  json.key("tolerance").begin_object();
  json.key("translation_mm").value(o.tolerance.translation_m * 1e3);
  json.key("rotation_deg").value(o.tolerance.rotation_deg);
  json.end_object();
}

void write_distribution(JsonWriter& json, const Options& o, const sil::Scenario& base) {
  const sil::StartDistribution& d = o.distribution;
  json.key("distribution").begin_object();
  json.key("seed").value(static_cast<long long>(o.seed));
  json.key("starts").value(o.starts);
  json.key("look_at_radius_m").value(d.look_at_radius);
  json.key("tilt_max_deg").value(d.tilt_max_deg);
  json.key("roll_max_deg").value(d.roll_max_deg);
  json.key("distance_min_m").value(d.distance_min);
  json.key("distance_max_m").value(d.distance_max);
  json.key("margin_px").value(d.margin_px);
  json.key("tracker_focal_scale").value(base.tracker_camera.px / base.camera.px);
  json.key("tracker_principal_offset_px").begin_array();
  json.value(base.tracker_camera.u0 - base.camera.u0).value(base.tracker_camera.v0 - base.camera.v0);
  json.end_array();
  json.key("desired_depth_told_m").value(base.told_desired_depth());
  json.end_object();
}

void write_run_parameters(JsonWriter& json, const Run& r, bool sweep) {
  json.key("index").value(r.start.index);
  if (sweep) {
    json.key("focal_scale").value(r.focal_scale);
    json.key("principal_point_shift_px").begin_array().value(r.shift_u).value(r.shift_v).end_array();
    json.key("desired_depth_told_m").value(r.scenario.told_desired_depth());
  } else {
    json.key("tilt_deg").value(r.start.tilt_deg);
    json.key("azimuth_deg").value(r.start.azimuth_deg);
    json.key("roll_deg").value(r.start.roll_deg);
    json.key("distance_m").value(r.start.distance);
    json.key("look_at_m").begin_array().value(r.start.look_at.x()).value(r.start.look_at.y()).end_array();
    json.key("rejected_draws").value(r.start.rejected);
  }
  json.key("initial_pose");
  write_pose(json, r.start.cMo);
}

void write_outcome(JsonWriter& json, const sil::StartOutcome& o) {
  json.key("outcome").value(o.success ? "success" : "failure");
  json.key("cause").value(o.cause);
  json.key("detail").value(o.detail);
  json.key("iterations").value(o.iterations);
  json.key("converged_at").value(o.converged_at);
  json.key("settled_at").value(o.settled_at);
  json.key("controller_converged").value(o.controller_converged);
  json.key("final_translation_error_mm").value(o.translation_error_mm);
  json.key("final_rotation_error_deg").value(o.rotation_error_deg);
  json.key("min_visible_fraction").value(o.min_visible_fraction);
  json.key("initial_error_norm").value(o.initial_error_norm);
  json.key("final_error_norm").value(o.final_error_norm);
  json.key("wall_s").value(o.wall_s);
}

void write_summary(JsonWriter& json, const std::vector<sil::StartOutcome>& outcomes, double wall_s) {
  std::map<std::string, int> causes;
  std::vector<double> iterations;
  std::vector<double> walls;
  int successes = 0;
  int out_of_reach = 0;
  for (const sil::StartOutcome& o : outcomes) {
    walls.push_back(o.wall_s);
    if (o.cause == sil::kOutOfReach) ++out_of_reach;
    if (!o.success) {
      ++causes[o.cause];
      continue;
    }
    ++successes;
    iterations.push_back(iterations_to_success(o));
  }
  json.key("summary").begin_object();
  json.key("runs").value(static_cast<int>(outcomes.size()));
  json.key("successes").value(successes);
  json.key("success_rate").value(outcomes.empty() ? 0.0 : static_cast<double>(successes) / static_cast<double>(outcomes.size()));
  // The starts the arm can hold: the servo's own rate, without the workspace's.
  const int reachable = static_cast<int>(outcomes.size()) - out_of_reach;
  json.key("reachable_runs").value(reachable);
  json.key("success_rate_of_reachable").value(reachable == 0 ? 0.0 : static_cast<double>(successes) / reachable);
  json.key("causes").begin_object();
  for (const auto& [cause, count] : causes) json.key(cause).value(count);
  json.end_object();
  json.key("median_iterations").value(median(iterations));
  json.key("median_run_wall_s").value(median(walls));
  json.key("total_wall_s").value(wall_s);
  json.end_object();
}

void write_report(std::ostream& out, const Options& o, const sil::Scenario& base, const std::vector<Run>& runs,
                  const std::vector<sil::StartOutcome>& outcomes, double wall_s) {
  JsonWriter json(out);
  json.begin_object();
  write_settings(json, o, base);
  if (!o.sweep) write_distribution(json, o, base);
  json.key("runs").begin_array();
  for (std::size_t k = 0; k < runs.size(); ++k) {
    json.begin_object();
    write_run_parameters(json, runs[k], o.sweep);
    write_outcome(json, outcomes[k]);
    json.end_object();
  }
  json.end_array();
  write_summary(json, outcomes, wall_s);
  json.end_object();
  out << '\n';
}

// --- the picture -------------------------------------------------------------------------------

// The top of the y axis, in units of the data's extent: room above the points for the legend.
constexpr double kLegendRoom = 1.6;

cv::Mat3b start_picture(const Options& o, const std::vector<Run>& runs, const std::vector<sil::StartOutcome>& outcomes) {
  std::vector<sil::BasinPoint> points;
  for (std::size_t k = 0; k < runs.size(); ++k) points.push_back({runs[k].start.tilt_deg, runs[k].start.roll_deg, outcomes[k].cause});
  const double tilt = std::max(o.distribution.tilt_max_deg, 1.0);
  const double roll = std::max(o.distribution.roll_max_deg, 1.0);
  const sil::BasinAxes axes{"Basin of convergence: " + std::to_string(runs.size()) + " random starts", "tilt (deg)",
                            "roll (deg)", {-0.04 * tilt, 1.04 * tilt}, {-1.06 * roll, kLegendRoom * roll}};
  return sil::basin_picture(points, axes, {900, 700});
}

cv::Mat3b sweep_picture(const std::vector<Run>& runs, const std::vector<sil::StartOutcome>& outcomes) {
  std::vector<cv::Mat3b> panels;
  for (const double focal : {0.75, 1.25}) {
    std::vector<sil::BasinPoint> points;
    for (std::size_t k = 0; k < runs.size(); ++k) {
      if (runs[k].focal_scale == focal) points.push_back({runs[k].shift_u, runs[k].shift_v, outcomes[k].cause});
    }
    char title[64];
    (void)std::snprintf(title, sizeof title, "Calibration errors: focal x%.2f", focal);
    panels.push_back(sil::basin_picture(
        points, {title, "principal point shift u (px)", "shift v (px)", {-26.0, 26.0}, {-26.0, kLegendRoom * 20.0}},
        {600, 560}));
  }
  cv::Mat3b image;
  cv::hconcat(panels, image);
  return image;
}

void write_outputs(const Options& o, const sil::Scenario& base, const std::vector<Run>& runs,
                   const std::vector<sil::StartOutcome>& outcomes, double wall_s) {
  if (o.out.empty()) {
    write_report(std::cout, o, base, runs, outcomes, wall_s);
    return;
  }
  const std::string json_path = (std::filesystem::path(o.out) / "basin.json").string();
  std::ofstream out(json_path);
  write_report(out, o, base, runs, outcomes, wall_s);
  if (!out) throw DataError{json_path + ": cannot write"};
  const std::string png_path = (std::filesystem::path(o.out) / "basin.png").string();
  plot::save_png(o.sweep ? sweep_picture(runs, outcomes) : start_picture(o, runs, outcomes), png_path);
  if (!o.quiet) std::fprintf(stderr, "vs-basin: %s and basin.png in %s\n", "basin.json", o.out.c_str());
}

void create_output_folder(const Options& o) {
  if (o.out.empty()) return;
  std::error_code ec;
  std::filesystem::create_directories(o.out, ec);
  if (ec) throw DataError{o.out + ": cannot create the output folder: " + ec.message()};
}

int run(const Options& o) {
  const sil::Scenario base = base_scenario(o);
  create_output_folder(o);
  std::vector<Run> runs;
  try {
    runs = o.sweep ? calibration_sweep(base, o) : random_starts(base, o);
  } catch (const std::runtime_error& e) {
    throw DataError{e.what()};
  }
  std::vector<sil::Scenario> scenarios(runs.size());
  std::transform(runs.begin(), runs.end(), scenarios.begin(), [](const Run& r) { return r.scenario; });
  Progress progress(o.quiet, runs.size());
  const auto start = std::chrono::steady_clock::now();
  const std::vector<sil::StartOutcome> outcomes = sil::run_forked(
      scenarios, o.tolerance, o.jobs, [&](int index, const sil::StartOutcome& outcome, int done) { progress(index, outcome, done); });
  progress.finish();
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  write_outputs(o, base, runs, outcomes, wall_s);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  vservo::silence_opencv_log();
  // One thread per worker: the workers are the parallelism, and a thread pool must not exist
  // when they are forked.
  cv::setNumThreads(1);
  return vservo::hal::run_tool("vs-basin", [&] { return run(parse(argc, argv)); });
}
