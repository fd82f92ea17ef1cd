// vs-tracker: the host tracker as a process. It measures real images — an image sequence, a video
// or a camera — and sends their moments or the tracked pose over SocketCAN to vs-controller, after
// configuring and enabling it from its settings file (docs/tracker-process.md).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>
#include <string>

#include <opencv2/imgcodecs.hpp>

#include "vservo/hal/argument_reader.hpp"
#include "vservo/hal/tool_main.hpp"
#include "vservo/host/opencv_log.hpp"
#include "vservo/measurement/dense_moment_measurement.hpp"
#include "vservo/measurement/model_pose_measurement.hpp"
#include "vservo/measurement/tracked_point_moment_measurement.hpp"
#include "vservo/process/frame_display.hpp"
#include "vservo/process/socketcan_connection.hpp"
#include "vservo/process/tracker_settings.hpp"
#include "vservo/runner/run_loop.hpp"
#include "vservo/runner/pose_overlay.hpp"
#include "vservo/runner/run_outputs.hpp"
#include "vservo/source/image_sequence_pattern.hpp"
#include "vservo/source/video_source.hpp"
#include "vservo/tracker/cao_model.hpp"
#include "vservo/tracker/pose_file.hpp"
#include "vservo/tracker/tracker_parameters.hpp"

using vservo::hal::ArgumentReader;
using vservo::hal::DataError;
using vservo::hal::UsageError;

namespace {

using namespace vservo;

constexpr const char* kUsage = R"(usage: vs-tracker --settings FILE (--images PATTERN | --video FILE | --camera N) [options]

The host tracker on real images: it configures the controller (vs-controller, on the same CAN
interface) from its settings file — the servo, the limits, the reference (the moments of the
desired image, or the desired pose of a .cao model) — enables it, then measures one image per
period and sends its moments or the tracked pose, until the controller reports convergence (plus
the settings' extra iterations), a fault, the iteration limit or the end of the images. It then
disables the controller (zero velocity). For simulated images over CAN, see vs-sim --can.

images:
  --images PATTERN     an image sequence: one integer conversion %d, %Nd or %0Nd names the frames
                       (seq/image%04d.png; %% for a percent sign), read from index 0 or 1 to the
                       first missing file
  --video FILE         a video file
  --camera N           camera device N (OpenCV VideoCapture)
  --camera-model FILE  intrinsics YAML of the camera (OpenCV calibration format; default: the
                       settings' camera section)
  --desired-image FILE the image taught at the desired pose (dense moments, tracked points: the
                       points are its corners)

options:
  --settings FILE      the tracker's settings (measurement, camera, controller, run; vs-sim writes
                       tracker.yaml for every dense-moment scenario it runs)
  --can IFACE          CAN interface (default vcan0)
  --mode MODE          lockstep: wait for the controller's step after each image (default);
                       free: images at --rate on the real clock
  --rate HZ            free-running image rate (default: one per control period)
  --watchdog-periods N measurement watchdog told to the controller, 1..255 (default 3)
  --timeout S          how long to wait for the controller (default 10 s)
  --key FILE           the installation's bus key, the controller's too (32 hex digits; required:
                       docs/protocol.md, "Authentication")
  --max-iterations N   override the settings' run.max_iterations
  --out DIR            write log.csv, summary.json and the plots there; for a pose measurement
                       also overlay.avi (every image with the model at the measured pose in
                       green, at the desired pose in blue) and overlay_strip.png (six of them)
  --no-plots           with --out: only log.csv and summary.json
  --display            show the images: current moments in green, desired in blue (or the model)
  --record FILE        record those images as a video (mp4v)
  --quiet              no log lines on stderr
  -h, --help           this text

exit status: 0 converged, 3 ran but did not converge, 1 cannot start (files, interface, no
             controller answering), 2 bad usage.
)";

struct Options {
  std::string settings;
  process::SocketCanOptions bus;
  source::VideoKind source = source::VideoKind::images;
  std::string source_path;
  std::string camera_model;
  std::string desired_image;
  int max_iterations = 0;
  std::string out;
  bool plots = true;
  bool display = false;
  std::string video;
};

void set_source(Options& o, source::VideoKind kind, const std::string& path) {
  if (!o.source_path.empty()) throw UsageError{"give one image source (--images, --video or --camera)"};
  o.source = kind;
  o.source_path = path;
}

void read_option(Options& o, ArgumentReader& args, const std::string& arg) {
  if (arg == "--settings") {
    o.settings = args.value(arg);
  } else if (process::read_socketcan_option(args, arg, o.bus)) {
    return;
  } else if (arg == "--images") {
    const std::string pattern = args.value(arg);
    const source::ImageSequencePatternResult parsed = source::ImageSequencePattern::parse(pattern);
    if (!parsed.pattern) throw UsageError{"--images: " + parsed.error};
    set_source(o, source::VideoKind::images, pattern);
  } else if (arg == "--video") {
    set_source(o, source::VideoKind::video, args.value(arg));
  } else if (arg == "--camera") {
    set_source(o, source::VideoKind::camera, args.value(arg));
  } else if (arg == "--camera-model") {
    o.camera_model = args.value(arg);
  } else if (arg == "--desired-image") {
    o.desired_image = args.value(arg);
  } else if (arg == "--max-iterations") {
    o.max_iterations = static_cast<int>(args.integer(arg, 1, 10000000));
  } else if (arg == "--out") {
    o.out = args.value(arg);
  } else if (arg == "--no-plots") {
    o.plots = false;
  } else if (arg == "--display") {
    o.display = true;
  } else if (arg == "--record") {
    o.video = args.value(arg);
  } else if (arg == "--quiet") {
    o.bus.quiet = true;
  } else {
    throw UsageError{"unknown argument '" + arg + "'"};
  }
}

Options parse(int argc, char** argv) {
  Options o;
  ArgumentReader args(argc, argv);
  while (!args.done()) {
    const std::string arg = args.next();
    if (arg == "-h" || arg == "--help") {
      std::fputs(kUsage, stdout);
      std::exit(0);
    }
    read_option(o, args, arg);
  }
  if (o.settings.empty()) throw UsageError{"give the tracker's settings (--settings FILE)"};
  if (o.source_path.empty()) throw UsageError{"give an image source (--images, --video or --camera)"};
  return o;
}

Pose<double> read_pose(const std::string& path) {
  const tracker::PoseFileResult result = tracker::load_pose_file(path);
  if (!result.pose) throw DataError{result.error};
  return *result.pose;
}

// The measurement the settings ask for and the reference it gives at the desired pose.
struct Measuring {
  std::unique_ptr<measurement::Measurement> measurement;
  measurement::Observation desired;
  cv::Mat1b desired_image;
  const measurement::ModelPoseMeasurement* model = nullptr;  // for drawing
  std::optional<tracker::CaoModel> cao;                       // pose: the model, for the overlay
};

Measuring dense_measuring(const Options& o, const process::TrackerSettings& s) {
  if (o.desired_image.empty()) throw UsageError{"dense moments need the desired image (--desired-image FILE)"};
  Measuring m;
  auto dense = std::make_unique<measurement::DenseMomentMeasurement>(s.camera, s.binarization);
  m.desired_image = cv::imread(o.desired_image, cv::IMREAD_GRAYSCALE);
  if (m.desired_image.empty()) throw DataError{o.desired_image + ": cannot read the desired image"};
  m.desired = dense->measure_image(m.desired_image);
  if (!m.desired.valid) throw DataError{o.desired_image + ": no object in the desired image"};
  m.measurement = std::move(dense);
  return m;
}

// The points are chosen in the desired image; its moments are those of a tracker of its own that
// sees the desired image first (matched exactly onto itself), the servo's tracker matches the first
// camera image.
Measuring tracked_point_measuring(const Options& o, const process::TrackerSettings& s) {
  if (o.desired_image.empty()) throw UsageError{"tracked points need the desired image (--desired-image FILE)"};
  Measuring m;
  m.desired_image = cv::imread(o.desired_image, cv::IMREAD_GRAYSCALE);
  if (m.desired_image.empty()) throw DataError{o.desired_image + ": cannot read the desired image"};
  measurement::TrackedPointMomentCreation created =
      measurement::TrackedPointMomentMeasurement::create(m.desired_image, s.camera, s.tracked_points);
  if (!created.measurement) throw DataError{o.desired_image + ": tracked_points: " + created.error};
  source::Frame desired;
  desired.image = m.desired_image;
  m.desired = measurement::TrackedPointMomentMeasurement::like(*created.measurement)->measure(desired);
  if (!m.desired.valid) throw DataError{o.desired_image + ": the desired points are not found in the desired image"};
  m.measurement = std::move(created.measurement);
  return m;
}

Measuring pose_measuring(const process::TrackerSettings& s) {
  const tracker::CaoLoadResult loaded = tracker::load_cao_file(s.pose.model);
  if (!loaded.model) throw DataError{s.pose.model + ": " + tracker::describe(loaded.error)};
  const tracker::TrackerParameters parameters =
      s.pose.parameters.empty() ? tracker::TrackerParameters{} : tracker::load_tracker_parameters(s.pose.parameters);
  Measuring m;
  auto pose = std::make_unique<measurement::ModelPoseMeasurement>(*loaded.model, s.camera, parameters,
                                                                  read_pose(s.pose.initial_pose));
  m.model = pose.get();
  m.cao = *loaded.model;
  m.desired.kind = measurement::ObservationKind::pose;
  m.desired.valid = true;
  m.desired.cMo = read_pose(s.pose.desired_pose);
  m.measurement = std::move(pose);
  return m;
}

void log_progress(const Options& o, const runner::IterationRecord& r) {
  if (o.bus.quiet || r.iteration % 25 != 0) return;
  std::fprintf(stderr, "vs-tracker: image %d: |s-s*| %.4f  |v| %.3f m/s  |w| %.1f deg/s  measured in %.1f ms  %s\n",
               r.iteration, r.error_norm, r.velocity.head<3>().norm(), r.velocity.tail<3>().norm() * 180.0 / M_PI,
               r.measure_ms, protocol::to_string(r.state));
}

int run(const Options& o) {
  process::TrackerSettings s = process::load_tracker_settings(o.settings);
  if (!o.camera_model.empty()) s.camera = load_camera_intrinsics(o.camera_model);
  if (o.max_iterations > 0) s.run.max_iterations = o.max_iterations;
  Measuring m = s.measurement == process::TrackerMeasurement::dense            ? dense_measuring(o, s)
                : s.measurement == process::TrackerMeasurement::tracked_points ? tracked_point_measuring(o, s)
                                                                               : pose_measuring(s);
  const double period_s = s.controller.period_ms * 1e-3;
  const double frame_period_s = o.bus.rate_hz > 0.0 ? 1.0 / o.bus.rate_hz : period_s;
  process::FrameDisplay display(o.display, o.video, 1.0 / frame_period_s, s.camera, m.desired);
  source::VideoSource images(o.source, o.source_path);
  std::optional<runner::PoseOverlay> overlay;  // opens overlay.avi: before the bus too
  if (m.cao && !o.out.empty() && o.plots) overlay.emplace(*m.cao, s.camera, m.desired.cMo, o.out, 1.0 / frame_period_s);
  // Every file is checked before the bus is opened: a user learns of a bad file before a missing bus.
  process::SocketCanOptions bus = o.bus;
  bus.frame_period_s = frame_period_s;
  process::SocketCanConnection controller(bus);
  const double desired_depth =
      s.controller.desired_depth > 0.0 ? s.controller.desired_depth : m.desired.cMo.translation().z();
  controller.start(s.controller, desired_depth, m.desired);

  runner::RunLoopSettings loop_settings;
  loop_settings.run = s.run;
  loop_settings.period_s = period_s;
  runner::RunLoop loop(images, *m.measurement, controller, loop_settings);
  loop.set_frame_observer(
      [&](const source::Frame& f, const measurement::Observation& obs, const runner::IterationRecord& record) {
        display.show(f, obs, m.model);
        if (overlay) overlay->observe(f, obs, record);
      });
  loop.run([&](const runner::IterationRecord& r) { log_progress(o, r); });

  const runner::RunSummary summary = loop.summary(s.file);
  if (!o.bus.quiet) {
    std::fprintf(stderr, "vs-tracker: %s after %d images (%s); peak %.3f m/s, %.1f deg/s; median %.2f ms per image\n",
                 summary.converged ? "converged" : "did not converge", summary.iterations, summary.stop_reason.c_str(),
                 summary.peak_translation_speed_m_s, summary.peak_rotation_speed_deg_s, summary.median_measure_ms);
  }
  if (!o.out.empty()) {
    runner::RunPictures pictures;
    pictures.title = s.file;
    const bool pose_features = s.measurement == process::TrackerMeasurement::pose ||
                               s.controller.moment_law == runner::MomentLawChoice::plane_pose;
    pictures.names = pose_features ? runner::pose_feature_names() : runner::moment_feature_names();
    pictures.desired_image = m.desired_image;
    pictures.initial_image = loop.first_image();
    pictures.final_image = loop.last_image();
    if (m.cao) pictures.desired_cMo = m.desired.cMo;
    runner::write_run_outputs(o.out, loop.records(), summary, pictures, o.plots);
    if (overlay) overlay->finish();
  }
  return summary.converged ? 0 : 3;
}

}  // namespace

int main(int argc, char** argv) {
  vservo::silence_opencv_log();
  return vservo::hal::run_tool("vs-tracker", [&] {
    const Options options = parse(argc, argv);
    try {
      return run(options);
    } catch (const UsageError&) {
      throw;
    } catch (const std::runtime_error& e) {
      throw DataError{e.what()};
    }
  });
}
