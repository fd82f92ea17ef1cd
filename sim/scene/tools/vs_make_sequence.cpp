// vs-make-sequence: writes a synthetic model-tracking sequence — the frames of a textured
// object moving over clutter, with occlusion, lighting change and noise — with its ground truth,
// .cao model, camera file and initial pose.
#include <cmath>
#include <cstdio>
#include <ctime>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include <opencv2/imgcodecs.hpp>

#include "vservo/common/se3.hpp"
#include "vservo/host/camera_intrinsics.hpp"
#include "vservo/sim/scene/cao_writer.hpp"
#include "vservo/sim/scene/sequence_generator.hpp"

namespace {

using vservo::sim::scene::SequenceOptions;

void usage(std::FILE* out) {
  std::fprintf(out,
               "usage: vs-make-sequence OUTDIR --object box|nonconvex|box_cylinder [--frames N] [--seed S]\n"
               "                        [--width W --height H] [--noise SIGMA] [--no-occlusion] [--no-lighting]\n"
               "                        [--speed S] [--blur N] [--rich-texture]\n"
               "Renders a synthetic sequence for the model-based edge tracker into OUTDIR (created if needed):\n"
               "  image0000.png ...   8-bit grey frames 0..N-1 (30 Hz motion)\n"
               "  ground_truth.csv    frame,tx,ty,tz,tux,tuy,tuz,occluded_fraction: pose cMo of the object in\n"
               "                      the camera frame (m, theta-u rad) and the fraction of its projected area\n"
               "                      hidden by the occluder\n"
               "  model.cao           the object's ViSP .cao model (V1)\n"
               "  camera.yaml         the pinhole camera (f = 600 px at 640 px width, centre at the image centre)\n"
               "  init.pos            the frame-0 pose 'tx ty tz tux tuy tuz'\n"
               "Options: --frames N (default 150), --seed S (default 1: textures, clutter, noise), --width W\n"
               "--height H (default 640x480), --noise SIGMA (Gaussian, grey levels, default 2), --no-occlusion,\n"
               "--no-lighting (leave out those phases), --speed S (the motion S times faster, default 1),\n"
               "--blur N (motion blur: each frame the mean of N renderings over half a frame interval,\n"
               "default 1), --rich-texture (strong fine texture on every face, faces of nearly one grey:\n"
               "low-contrast edges). The same options give the same bytes.\n");
}

int usage_error(const std::string& message) {
  std::fprintf(stderr, "vs-make-sequence: %s (see --help)\n", message.c_str());
  return 2;
}

bool parse_int(const std::string& text, long long lo, long long hi, long long& out) {
  char* end = nullptr;
  const long long v = std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || v < lo || v > hi) return false;
  out = v;
  return true;
}

bool parse_double(const std::string& text, double& out) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v)) return false;
  out = v;
  return true;
}

struct Arguments {
  std::string dir;
  SequenceOptions options;
  bool object_given = false;
  bool help = false;
};

// Applies option `arg` with its `value` to `args`; returns the empty string or what is wrong.
std::string apply_option(const std::string& arg, const std::string& value, Arguments& args) {
  long long n = 0;
  if (arg == "--object") {
    const auto object = vservo::sim::scene::parse_scene_object(value);
    if (!object) return "--object: expected box, nonconvex or box_cylinder, got '" + value + "'";
    args.options.object = *object;
    args.object_given = true;
  } else if (arg == "--frames") {
    if (!parse_int(value, 1, 100000, n)) return "--frames: expected an integer in [1, 100000], got '" + value + "'";
    args.options.frames = static_cast<int>(n);
  } else if (arg == "--seed") {
    if (!parse_int(value, 0, 1LL << 62, n)) return "--seed: expected a non-negative integer, got '" + value + "'";
    args.options.seed = static_cast<std::uint64_t>(n);
  } else if (arg == "--width" || arg == "--height") {
    const bool width = arg == "--width";
    if (!parse_int(value, width ? 64 : 48, 8192, n)) {
      return arg + ": expected an integer in [" + (width ? "64" : "48") + ", 8192], got '" + value + "'";
    }
    (width ? args.options.width : args.options.height) = static_cast<int>(n);
  } else if (arg == "--blur") {
    if (!parse_int(value, 1, 64, n)) return "--blur: expected an integer in [1, 64], got '" + value + "'";
    args.options.blur_samples = static_cast<int>(n);
  } else if (arg == "--speed") {
    double speed = 0.0;
    if (!parse_double(value, speed) || !(speed > 0.0 && speed <= 100.0)) {
      return "--speed: expected a number in (0, 100], got '" + value + "'";
    }
    args.options.speed = speed;
  } else {  // --noise
    double sigma = 0.0;
    if (!parse_double(value, sigma) || sigma < 0.0) return "--noise: expected a sigma >= 0, got '" + value + "'";
    args.options.noise_sigma = sigma;
  }
  return "";
}

bool takes_value(const std::string& arg) {
  return arg == "--object" || arg == "--frames" || arg == "--seed" || arg == "--width" || arg == "--height" ||
         arg == "--noise" || arg == "--speed" || arg == "--blur";
}

// Parses argv into `args`; returns the empty string or what is wrong.
std::string parse(int argc, char** argv, Arguments& args) {
  for (int k = 1; k < argc; ++k) {
    const std::string arg = argv[k];
    if (arg == "--help" || arg == "-h") {
      args.help = true;
      return "";
    }
    if (arg == "--no-occlusion" || arg == "--no-lighting") {
      (arg == "--no-occlusion" ? args.options.occlusion : args.options.lighting) = false;
    } else if (arg == "--rich-texture") {
      args.options.rich_texture = true;
    } else if (takes_value(arg)) {
      if (k + 1 >= argc) return arg + " needs a value";
      std::string error = apply_option(arg, argv[++k], args);
      if (!error.empty()) return error;
    } else if (!arg.empty() && arg[0] != '-' && args.dir.empty()) {
      args.dir = arg;
    } else {
      return "unexpected argument '" + arg + "'";
    }
  }
  if (args.dir.empty()) return "missing OUTDIR";
  if (!args.object_given) return "missing --object";
  return "";
}

std::string pose_fields(const vservo::Pose<double>& cMo, char separator) {
  const Eigen::Vector3d t = cMo.translation();
  const Eigen::Vector3d tu = vservo::theta_u(Eigen::Matrix3d(cMo.linear()));
  char line[256];
  std::snprintf(line, sizeof line, "%.9f%c%.9f%c%.9f%c%.9f%c%.9f%c%.9f", t.x(), separator, t.y(), separator, t.z(),
                separator, tu.x(), separator, tu.y(), separator, tu.z());
  return line;
}

vservo::CameraIntrinsics intrinsics_of(const vservo::sim::scene::PinholeCamera& c) {
  vservo::CameraIntrinsics k;
  k.px = c.px;
  k.py = c.py;
  k.u0 = c.u0;
  k.v0 = c.v0;
  k.width = c.width;
  k.height = c.height;
  return k;
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path);
}

int run(const Arguments& args) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(args.dir, ec);
  if (ec) throw std::runtime_error("cannot create " + args.dir + ": " + ec.message());
  // Processor time, not wall time: the figure stays meaningful on a shared, loaded machine.
  const std::clock_t start = std::clock();
  const vservo::sim::scene::SequenceGenerator generator(args.options);
  write_text(args.dir + "/model.cao", vservo::sim::scene::to_cao(generator.model()));
  vservo::save_camera_intrinsics(intrinsics_of(generator.camera()), args.dir + "/camera.yaml");
  write_text(args.dir + "/init.pos", pose_fields(generator.pose(0), ' ') + "\n");
  std::string csv = "frame,tx,ty,tz,tux,tuy,tuz,occluded_fraction\n";
  double render_seconds = 0.0;
  for (int k = 0; k < args.options.frames; ++k) {
    const std::clock_t t0 = std::clock();
    const vservo::sim::scene::SequenceFrame frame = generator.render(k);
    render_seconds += static_cast<double>(std::clock() - t0) / CLOCKS_PER_SEC;
    char name[32];
    std::snprintf(name, sizeof name, "/image%04d.png", k);
    if (!cv::imwrite(args.dir + name, frame.image)) throw std::runtime_error("cannot write " + args.dir + name);
    char fraction[32];
    std::snprintf(fraction, sizeof fraction, ",%.6f\n", frame.occluded_fraction);
    csv += std::to_string(k) + "," + pose_fields(frame.cMo, ',') + fraction;
  }
  write_text(args.dir + "/ground_truth.csv", csv);
  const double total = static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
  std::printf("wrote %d frames of %s to %s: %.1f ms/frame rendering, %.1f ms/frame in all (processor time)\n",
              args.options.frames,
              vservo::sim::scene::scene_object_name(args.options.object).c_str(), args.dir.c_str(),
              1e3 * render_seconds / args.options.frames, 1e3 * total / args.options.frames);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Arguments args;
  const std::string error = parse(argc, argv, args);
  if (args.help) {
    usage(stdout);
    return 0;
  }
  if (!error.empty()) return usage_error(error);
  try {
    return run(args);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vs-make-sequence: %s\n", e.what());
    return 1;
  }
}
