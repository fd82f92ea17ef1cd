// vs-track: the model-based edge tracker over an image sequence, offline. See --help and
// docs/tracker.md.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/highgui.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "vservo/host/camera_intrinsics.hpp"
#include "vservo/tracker/cao_model.hpp"
#include "vservo/tracker/edge_tracker.hpp"
#include "vservo/tracker/model_drawing.hpp"
#include "vservo/tracker/pose_file.hpp"
#include "vservo/tracker/tracker_parameters.hpp"
#include "vservo/hal/tool_main.hpp"
#include "vservo/host/opencv_log.hpp"
#include "vservo/source/image_sequence_pattern.hpp"

using vservo::hal::DataError;
using vservo::hal::UsageError;

namespace {

using namespace vservo;
using namespace vservo::tracker;

constexpr const char* kHelp = R"(usage: vs-track --model M.cao --camera CAMERA.yaml --images PATTERN --init-pose P.pos
                [--config PARAMS.yaml] [--features edge|hybrid] [--out POSES.csv] [--display]
                [--video OUT.mp4]

Tracks a known object in an image sequence with Moving Edges and robust virtual visual servoing,
optionally with KLT points tracked on the model's visible faces.
  --model M.cao        the object's model, ViSP .cao V1 format, metres
  --camera CAMERA.yaml OpenCV calibration file (camera_matrix, image_width, image_height); the
                       images must be undistorted
  --images PATTERN     the frames: one integer conversion %d, %Nd or %0Nd (e.g. seq/image%04d.png;
                       %% for a percent sign), read from index 0 or 1 to the first missing file
  --init-pose P.pos    the object's pose in the camera frame at the first frame:
                       tx ty tz θux θuy θuz (metres, radians)
  --config PARAMS.yaml tracker parameters (keys in docs/tracker.md; unknown keys are errors)
  --features edge|hybrid
                       the pose from the edges alone, or from the edges and KLT points on the
                       visible faces (textured objects, fast motion); overrides the key
                       'features' of --config (default: edge)
  --out POSES.csv      one row per frame: frame,tx,ty,tz,tux,tuy,tuz,time_ms,sites,inliers,status
  --display            show each frame with the tracked model (needs a DISPLAY)
  --video OUT.mp4      write the frames with the tracked model drawn in green
Prints a summary line: frames, lost frames, median and 90th-percentile tracking time.
)";

struct Options {
  std::string model, camera, images, init_pose, config, out, video;
  std::optional<FeatureSet> features;
  bool display = false;
};

FeatureSet feature_set(const std::string& text) {
  if (const std::optional<FeatureSet> features = parse_feature_set(text)) return *features;
  throw UsageError{"--features: expected edge or hybrid, got '" + text + "'"};
}

Options parse(int argc, char** argv) {
  Options o;
  const auto value = [&](int& i) -> std::string {
    if (i + 1 >= argc) throw UsageError{std::string(argv[i]) + " needs a value"};
    return argv[++i];
  };
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      std::fputs(kHelp, stdout);
      std::exit(0);
    } else if (a == "--model") o.model = value(i);
    else if (a == "--camera") o.camera = value(i);
    else if (a == "--images") o.images = value(i);
    else if (a == "--init-pose") o.init_pose = value(i);
    else if (a == "--config") o.config = value(i);
    else if (a == "--features") o.features = feature_set(value(i));
    else if (a == "--out") o.out = value(i);
    else if (a == "--video") o.video = value(i);
    else if (a == "--display") o.display = true;
    else throw UsageError{"unknown option " + a};
  }
  if (o.model.empty() || o.camera.empty() || o.images.empty() || o.init_pose.empty()) {
    throw UsageError{"--model, --camera, --images and --init-pose are required"};
  }
  return o;
}

Pose<double> read_pose_file(const std::string& path) {
  const PoseFileResult result = load_pose_file(path);
  if (!result.pose) throw DataError{result.error};
  return *result.pose;
}

source::ImageSequencePattern image_pattern(const std::string& text) {
  source::ImageSequencePatternResult parsed = source::ImageSequencePattern::parse(text);
  if (!parsed.pattern) throw UsageError{"--images: " + parsed.error};
  return *parsed.pattern;
}

std::size_t first_index(const source::ImageSequencePattern& pattern) {
  if (const std::optional<std::size_t> first = pattern.first_index()) return *first;
  throw DataError{"no image at " + pattern.path(0) + " or " + pattern.path(1)};
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(std::lround(q * static_cast<double>(v.size() - 1)))];
}

struct Outputs {
  std::ofstream csv;
  cv::VideoWriter video;
  bool display = false;
};

void open_outputs(const Options& o, const CameraIntrinsics& camera, Outputs& out) {
  if (!o.out.empty()) {
    out.csv.open(o.out);
    if (!out.csv) throw DataError{o.out + ": cannot write"};
    out.csv << "frame,tx,ty,tz,tux,tuy,tuz,time_ms,sites,inliers,status\n";
  }
  if (!o.video.empty()) {
    out.video.open(o.video, cv::VideoWriter::fourcc('m', 'p', '4', 'v'), 25.0, cv::Size(camera.width, camera.height));
    if (!out.video.isOpened()) throw DataError{o.video + ": cannot open the video writer"};
  }
  if (o.display) {
    const char* display = std::getenv("DISPLAY");
    out.display = display != nullptr && *display != '\0';
    if (!out.display) std::fprintf(stderr, "vs-track: --display ignored: no DISPLAY (use --video to see the result)\n");
  }
}

void write_row(std::ofstream& csv, int frame, const Pose<double>& cMo, double ms, const FrameQuality& q) {
  const Eigen::Vector3d t = cMo.translation();
  const Eigen::Vector3d r = theta_u(Eigen::Matrix3d(cMo.linear()));
  char row[256];
  std::snprintf(row, sizeof row, "%d,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.4f,%d,%d,%s\n", frame, t.x(), t.y(), t.z(), r.x(),
                r.y(), r.z(), ms, q.sites, q.inliers, to_string(q.status));
  csv << row;
}

void show(Outputs& out, const cv::Mat& gray, const EdgeTracker& tracker) {
  if (!out.video.isOpened() && !out.display) return;
  cv::Mat colour;
  cv::cvtColor(gray, colour, cv::COLOR_GRAY2BGR);
  draw_model(colour, tracker, cv::Scalar(0, 255, 0), false);
  if (out.video.isOpened()) out.video.write(colour);
  if (out.display) {
    cv::imshow("vs-track", colour);
    cv::waitKey(1);
  }
}

int run(const Options& o) {
  const CaoLoadResult loaded = load_cao_file(o.model);
  if (!loaded.model) throw DataError{o.model + ": " + describe(loaded.error)};
  const CameraIntrinsics camera = load_camera_intrinsics(o.camera);
  TrackerParameters parameters = o.config.empty() ? TrackerParameters{} : load_tracker_parameters(o.config);
  if (o.features) parameters.features = *o.features;
  EdgeTracker tracker(*loaded.model, camera, parameters);
  tracker.initialise(read_pose_file(o.init_pose));
  Outputs out;
  open_outputs(o, camera, out);
  std::vector<double> times;
  int lost = 0;
  const source::ImageSequencePattern images = image_pattern(o.images);
  for (std::size_t index = first_index(images);; ++index) {
    const std::string path = images.path(index);
    if (!std::ifstream(path)) break;
    const cv::Mat gray = cv::imread(path, cv::IMREAD_GRAYSCALE);
    if (gray.empty()) throw DataError{path + ": cannot read the image"};
    if (gray.cols != camera.width || gray.rows != camera.height) throw DataError{path + ": not the camera's size"};
    const auto start = std::chrono::steady_clock::now();
    const FrameQuality q = tracker.track(gray);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    times.push_back(ms);
    if (q.status != TrackingStatus::ok) ++lost;
    if (out.csv.is_open()) write_row(out.csv, static_cast<int>(index), tracker.pose(), ms, q);
    show(out, gray, tracker);
  }
  std::printf("vs-track: %zu frames, %d lost, median %.3f ms, p90 %.3f ms per frame\n", times.size(), lost,
              percentile(times, 0.5), percentile(times, 0.9));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  vservo::silence_opencv_log();
  return vservo::hal::run_tool("vs-track", [&] { return run(parse(argc, argv)); });
}
