// vs-tracker: the host tracker as a process (issue 5). It measures images — rendered by the
// scenario's simulated camera at the pose the controller's telemetry gives, or from files or a
// camera — and sends their moments over SocketCAN to vs-controller, after configuring and
// enabling it from the scenario.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "vservo/hal/argument_reader.hpp"
#include "vservo/hal/tool_main.hpp"
#include "vservo/host/opencv_log.hpp"
#include "vservo/process/tracker_process.hpp"

using vservo::hal::ArgumentReader;
using vservo::hal::DataError;
using vservo::hal::UsageError;
using vservo::process::ImageSourceKind;
using vservo::process::TrackerProcessOptions;

namespace {

constexpr const char* kUsage = R"(usage: vs-tracker --scenario FILE [--can IFACE] [--mode lockstep|free] [options]

The host tracker: it configures the controller (vs-controller, on the same CAN interface) from
the scenario's controller section and the desired image, enables it, then measures one image per
period and sends its moments, until the controller reports convergence (plus the scenario's extra
iterations), a fault, or the iteration limit. It then disables the controller (zero velocity).

Images (default: the scenario's simulated camera, rendered at the camera pose given by the
controller's joint-state telemetry):
  --images PATTERN     an image sequence, printf pattern (seq/image%04d.png)
  --video FILE         a video file
  --camera N           camera device N (OpenCV VideoCapture)
  --camera-model FILE  intrinsics YAML of the real camera (default: the scenario's tracker camera)
  --desired-image FILE the image taught at the desired pose (needed with a real source)

options:
  --can IFACE          CAN interface (default vcan0)
  --mode MODE          lockstep: wait for the controller's step after each image (default);
                       free: images at --rate on the real clock
  --rate HZ            free-running image rate (default: one per control period)
  --watchdog-periods N measurement watchdog told to the controller, 1..255 (default 3)
  --timeout S          how long to wait for the controller (default 10 s)
  --max-iterations N   override the scenario's run.max_iterations
  --out DIR            write log.csv and summary.json there
  --display            show the images: current moments in green, desired in blue
  --record FILE        record those images as a video (mp4v)
  --quiet              no log lines on stderr
  -h, --help           this text

exit status: 0 converged, 3 ran but did not converge, 1 cannot start (files, interface, no
             controller answering), 2 bad usage.
)";

void set_source(TrackerProcessOptions& o, ImageSourceKind kind, const std::string& path) {
  if (o.source != ImageSourceKind::simulated) throw UsageError{"give one image source (--images, --video or --camera)"};
  o.source = kind;
  o.source_path = path;
}

TrackerProcessOptions parse(int argc, char** argv) {
  TrackerProcessOptions o;
  ArgumentReader args(argc, argv);
  while (!args.done()) {
    const std::string arg = args.next();
    if (arg == "-h" || arg == "--help") {
      std::fputs(kUsage, stdout);
      std::exit(0);
    } else if (arg == "--scenario") {
      o.scenario = args.value(arg);
    } else if (arg == "--can") {
      o.interface = args.value(arg);
    } else if (arg == "--mode") {
      const std::string mode = args.value(arg);
      if (mode != "lockstep" && mode != "free") throw UsageError{"--mode: expected lockstep or free, got '" + mode + "'"};
      o.lockstep = mode == "lockstep";
    } else if (arg == "--images") {
      set_source(o, ImageSourceKind::images, args.value(arg));
    } else if (arg == "--video") {
      set_source(o, ImageSourceKind::video, args.value(arg));
    } else if (arg == "--camera") {
      set_source(o, ImageSourceKind::camera, args.value(arg));
    } else if (arg == "--camera-model") {
      o.camera_model = args.value(arg);
    } else if (arg == "--desired-image") {
      o.desired_image = args.value(arg);
    } else if (arg == "--rate") {
      o.rate_hz = args.number(arg, 0.0, 1000.0);
    } else if (arg == "--watchdog-periods") {
      o.watchdog_periods = static_cast<int>(args.integer(arg, 1, 255));
    } else if (arg == "--timeout") {
      o.timeout_s = args.number(arg, 0.0, 3600.0);
    } else if (arg == "--max-iterations") {
      o.max_iterations = static_cast<int>(args.integer(arg, 1, 10000000));
    } else if (arg == "--out") {
      o.out = args.value(arg);
    } else if (arg == "--display") {
      o.display = true;
    } else if (arg == "--record") {
      o.video = args.value(arg);
    } else if (arg == "--quiet") {
      o.quiet = true;
    } else {
      throw UsageError{"unknown argument '" + arg + "'"};
    }
  }
  if (o.scenario.empty()) throw UsageError{"give a scenario (--scenario FILE)"};
  if (o.source != ImageSourceKind::simulated && o.desired_image.empty()) {
    throw UsageError{"a real image source needs --desired-image FILE"};
  }
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  vservo::silence_opencv_log();
  return vservo::hal::run_tool("vs-tracker", [&] {
    const TrackerProcessOptions options = parse(argc, argv);
    try {
      vservo::process::TrackerProcess process(options);
      return process.run();
    } catch (const std::runtime_error& e) {
      throw DataError{e.what()};
    }
  });
}
