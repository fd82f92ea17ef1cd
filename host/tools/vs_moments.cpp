// vs-moments: image moments, decoupled moment features and their interaction matrix for one image
// (dense moments of the binarised object) or one set of tracked points (discrete moments), as one
// JSON object on stdout. Errors: one line on stderr, exit status 1 (bad data) or 2 (bad usage).
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "vservo/common/centred_moments.hpp"
#include "vservo/core/control_law.hpp"
#include "vservo/core/feature_error.hpp"
#include "vservo/core/interaction_model.hpp"
#include "vservo/core/invariant_selection.hpp"
#include "vservo/host/camera_intrinsics.hpp"
#include "vservo/host/image_moments.hpp"
#include "vservo/host/json_writer.hpp"
#include "vservo/host/moment_overlay.hpp"
#include "vservo/host/point_file.hpp"
#include "vservo/hal/tool_main.hpp"
#include "vservo/host/opencv_log.hpp"

using vservo::hal::DataError;
using vservo::hal::UsageError;

namespace {

using namespace vservo;

constexpr const char* kUsage = R"(usage: vs-moments [IMAGE] --camera CAMERA.yaml [options]

Moments up to order 6, the decoupled features (xn, yn, an, two invariants, alpha) and their
interaction matrix for the object in IMAGE (binarised; dense moments) or for the points of
--points (discrete moments; IMAGE may then be omitted); with --desired, also the error to the
desired features and one step of the control law. Prints one JSON object.

options:
  --camera FILE          OpenCV calibration YAML (camera_matrix, distortion_coefficients,
                         image_width, image_height); required
  --threshold N|otsu     binarisation threshold, 0..255, or Otsu's method (default: otsu)
  --dark-object          the object is darker than the background (default: brighter)
  --points FILE          tracked points, one 'u v' pixel pair a line: discrete moments
  --desired-depth Z      Z* in metres (default 0.5)
  --desired-area A       a* (default: the current a, so an = Z*)
  --plane A,B,C          object plane 1/Z = Ax + By + C (default 0,0,1/Z*)
  --symmetric            centro-symmetric object: invariants sx, sy and alpha mod pi
  --invariants auto|P,Q  the two invariants (c1..c10, sx, sy, px, py); auto (default) picks the
                         pair with the best-conditioned interaction matrix for this object
  --overlay OUT.png      also draw the centre, the equivalent ellipse and the oriented axis
                         alpha over the image: current in green, desired in blue
  --desired IMAGE        the desired image: adds the desired features, the error s - s* and
                         one step of the control law v = -lambda L^+ (s - s*) to the output
                         (a*, alpha's orientation and the invariants then come from it)
  --desired-points FILE  the same for points
  --gain LAMBDA          control gain (default 0.5)
  --interaction M        desired|current|mean: the L inverted by the control law (default mean)
  -h, --help             this text
)";

struct Source {
  std::string image;
  std::string points;
  bool given() const { return !image.empty() || !points.empty(); }
};

struct Options {
  Source current;
  Source desired;
  std::string camera;
  std::optional<int> threshold;  // empty: Otsu
  bool dark = false;
  double desired_depth = 0.5;
  std::optional<double> desired_area;
  std::optional<Plane<double>> plane;
  bool symmetric = false;
  std::optional<FeatureConfig> invariants;  // empty: auto
  std::string overlay;
  double gain = 0.5;
  InteractionModel interaction = InteractionModel::mean;
};

double parse_number(const std::string& text, const char* option) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(value)) {
    throw UsageError{std::string(option) + ": not a number: '" + text + "'"};
  }
  return value;
}

std::optional<Invariant> invariant_by_name(const std::string& name) {
  for (int k = 0; k < kInvariantCount; ++k) {
    if (name == invariant_name(static_cast<Invariant>(k))) return static_cast<Invariant>(k);
  }
  return std::nullopt;
}

Options parse(int argc, char** argv) {
  Options o;
  auto next = [&](int& k, const char* option) -> std::string {
    if (k + 1 >= argc) throw UsageError{std::string(option) + " needs a value"};
    return argv[++k];
  };
  for (int k = 1; k < argc; ++k) {
    const std::string arg = argv[k];
    if (arg == "-h" || arg == "--help") {
      std::fputs(kUsage, stdout);
      std::exit(0);
    } else if (arg == "--camera") {
      o.camera = next(k, "--camera");
    } else if (arg == "--points") {
      o.current.points = next(k, "--points");
    } else if (arg == "--desired") {
      o.desired.image = next(k, "--desired");
    } else if (arg == "--desired-points") {
      o.desired.points = next(k, "--desired-points");
    } else if (arg == "--gain") {
      o.gain = parse_number(next(k, "--gain"), "--gain");
      if (!(o.gain > 0)) throw UsageError{"--gain must be positive"};
    } else if (arg == "--interaction") {
      const std::string v = next(k, "--interaction");
      if (v == "desired") {
        o.interaction = InteractionModel::desired;
      } else if (v == "current") {
        o.interaction = InteractionModel::current;
      } else if (v == "mean") {
        o.interaction = InteractionModel::mean;
      } else {
        throw UsageError{"--interaction: expected desired, current or mean, got '" + v + "'"};
      }
    } else if (arg == "--threshold") {
      const std::string t = next(k, "--threshold");
      if (t != "otsu") {
        const double value = parse_number(t, "--threshold");
        if (value < 0 || value > 255 || value != static_cast<int>(value)) {
          throw UsageError{"--threshold: expected an integer 0..255 or 'otsu', got '" + t + "'"};
        }
        o.threshold = static_cast<int>(value);
      }
    } else if (arg == "--dark-object") {
      o.dark = true;
    } else if (arg == "--desired-depth") {
      o.desired_depth = parse_number(next(k, "--desired-depth"), "--desired-depth");
      if (!(o.desired_depth > 0)) throw UsageError{"--desired-depth must be positive"};
    } else if (arg == "--desired-area") {
      o.desired_area = parse_number(next(k, "--desired-area"), "--desired-area");
      if (!(*o.desired_area > 0)) throw UsageError{"--desired-area must be positive"};
    } else if (arg == "--plane") {
      std::stringstream fields(next(k, "--plane"));
      std::string a;
      std::string b;
      std::string c;
      std::string extra;
      if (!std::getline(fields, a, ',') || !std::getline(fields, b, ',') || !std::getline(fields, c, ',') ||
          std::getline(fields, extra, ',')) {
        throw UsageError{"--plane: expected A,B,C"};
      }
      o.plane = Plane<double>{parse_number(a, "--plane"), parse_number(b, "--plane"), parse_number(c, "--plane")};
    } else if (arg == "--overlay") {
      o.overlay = next(k, "--overlay");
    } else if (arg == "--symmetric") {
      o.symmetric = true;
    } else if (arg == "--invariants") {
      const std::string v = next(k, "--invariants");
      if (v != "auto") {
        const auto comma = v.find(',');
        const auto p = invariant_by_name(v.substr(0, comma));
        const auto q = comma == std::string::npos ? std::nullopt : invariant_by_name(v.substr(comma + 1));
        if (!p || !q || *p == *q) throw UsageError{"--invariants: expected auto or two different names of c1..c10, sx, sy, px, py"};
        o.invariants = FeatureConfig{*p, *q, AlphaMode::oriented};
      }
    } else if (!arg.empty() && arg[0] == '-') {
      throw UsageError{"unknown option '" + arg + "'"};
    } else if (o.current.image.empty()) {
      o.current.image = arg;
    } else {
      throw UsageError{"unexpected argument '" + arg + "'"};
    }
  }
  if (o.camera.empty()) throw UsageError{"--camera is required"};
  if (!o.current.given()) throw UsageError{"give an IMAGE or --points"};
  if (!o.desired.image.empty() && !o.desired.points.empty()) throw UsageError{"give --desired or --desired-points, not both"};
  if (o.desired.given() && o.desired.points.empty() != o.current.points.empty()) {
    throw UsageError{"current and desired must be of one kind: images (dense) or points (discrete)"};
  }
  return o;
}

struct Measurement {
  MomentSet<double> moments;
  cv::Mat image;                    // empty for points without an image
  std::vector<cv::Point2d> points;  // empty for an image
};

cv::Mat read_image(const std::string& path, const CameraIntrinsics& camera) {
  cv::Mat gray = cv::imread(path, cv::IMREAD_GRAYSCALE);
  if (gray.empty()) throw DataError{path + ": cannot read image"};
  if (gray.cols != camera.width || gray.rows != camera.height) {
    throw DataError{path + ": image is " + std::to_string(gray.cols) + "x" + std::to_string(gray.rows) +
                    " but the camera file says " + std::to_string(camera.width) + "x" + std::to_string(camera.height)};
  }
  return gray;
}

Measurement measure(const Source& source, const Options& o, const CameraIntrinsics& camera) {
  Measurement out;
  if (!source.image.empty()) out.image = read_image(source.image, camera);
  if (!source.points.empty()) {
    out.points = load_pixel_points(source.points);
    out.moments = pixel_point_moments(out.points, camera);
  } else {
    const Binarization b{o.threshold ? *o.threshold : otsu_threshold(out.image), o.dark ? ObjectPolarity::dark : ObjectPolarity::bright};
    out.moments = image_dense_moments(out.image, camera, b);
    if (!(out.moments.m[0] > 0)) {
      throw DataError{source.image + ": no object pixels after binarisation (threshold " + std::to_string(b.threshold) + ")"};
    }
  }
  if (const FeatureStatus s = validate_moments(out.moments); s != FeatureStatus::ok) {
    throw DataError{(source.points.empty() ? source.image : source.points) + ": " + to_string(s)};
  }
  return out;
}

void write_moments(JsonWriter& json, const char* name, const char* prefix, const MomentArray<double>& values, int order) {
  json.key(name).begin_object();
  for_each_moment(order, [&](int i, int j, int index) {
    if (std::string(prefix) == "mu" && i + j == 1) return;  // μ10 = μ01 = 0 by definition
    json.key(std::string(prefix) + std::to_string(i) + std::to_string(j)).value(values[static_cast<std::size_t>(index)]);
  });
  json.end_object();
}

void write_vector(JsonWriter& json, const char* name, const FeatureVector<double>& v, const char* const* keys) {
  json.key(name).begin_object();
  for (int k = 0; k < kFeatureCount; ++k) json.key(keys[k]).value(v(k));
  json.end_object();
}

void require_ok(FeatureStatus status, const char* what) {
  if (status != FeatureStatus::ok) throw DataError{std::string(what) + ": " + to_string(status)};
}

// The invariants and α mode: forced by --invariants, else the best-conditioned pair at the
// reference moments (the desired ones when given).
FeatureConfig choose_features(const Options& o, const MomentSet<double>& reference, const Plane<double>& desired_plane) {
  const ObjectSymmetry symmetry = o.symmetric ? ObjectSymmetry::centro_symmetric : ObjectSymmetry::non_symmetric;
  FeatureConfig config = FeatureConfig::for_object(symmetry, reference.kind);
  if (o.invariants) {
    config.first = o.invariants->first;
    config.second = o.invariants->second;
    return config;
  }
  const auto choice = select_invariants(reference, desired_plane, o.desired_depth, symmetry);
  require_ok(choice.status, "features");
  return choice.config;
}

// Everything the tool computes, before it is printed or drawn.
struct Result {
  Measurement current;
  std::optional<Measurement> desired;
  FeatureConfig config;
  FeatureSample<double> at_current;
  FeatureSample<double> at_desired;      // when desired
  FeatureVector<double> error;           // s − s*, when desired
  ControlCommand<double> command;        // when desired
};

Result compute(const Options& o, const CameraIntrinsics& camera) {
  Result r;
  r.current = measure(o.current, o, camera);
  if (o.desired.given()) r.desired = measure(o.desired, o, camera);
  // Without a desired image the current one is its own reference (a* = a, α's orientation).
  const MomentSet<double>& reference = r.desired ? r.desired->moments : r.current.moments;
  const Plane<double> desired_plane = Plane<double>::fronto_parallel(o.desired_depth);
  r.config = choose_features(o, reference, desired_plane);
  auto ref = make_feature_reference(reference, o.desired_depth, r.config);
  require_ok(ref.status, "features");
  if (o.desired_area) ref.reference.desired_area = *o.desired_area;
  r.at_current = compute_features_and_interaction(r.current.moments, o.plane ? *o.plane : desired_plane, r.config, ref.reference);
  require_ok(r.at_current.status, "features");
  if (!r.desired) return r;
  r.at_desired = compute_features_and_interaction(r.desired->moments, desired_plane, r.config, ref.reference);
  require_ok(r.at_desired.status, "desired features");
  ControlLawConfig<double> law;
  law.gain = AdaptiveGain<double>::constant(o.gain);
  r.error = feature_error(r.at_current.s, r.at_desired.s, r.config.alpha);
  r.command = compute_velocity(r.error, select_interaction(o.interaction, r.at_desired.interaction, r.at_current.interaction), law);
  return r;
}

void write_json(const Options& o, const Result& r) {
  const MomentSet<double>& m = r.current.moments;
  const FeatureSample<double>& sample = r.at_current;
  JsonWriter json(std::cout);
  json.begin_object();
  json.key("kind").value(m.kind == MomentKind::dense ? "dense" : "discrete");
  write_moments(json, "moments", "m", m.m, kMaxMomentOrder);
  write_moments(json, "centered", "mu", centred_moments(m.m, kMaxMomentOrder), kMaxMomentOrder);
  const char* names[kFeatureCount] = {"xn", "yn", "an", invariant_name(r.config.first), invariant_name(r.config.second), "alpha"};
  write_vector(json, "features", sample.s, names);
  json.key("alpha_mode").value(r.config.alpha == AlphaMode::oriented ? "oriented" : "principal_axis");
  json.key("interaction_matrix").begin_array();
  for (int row = 0; row < kFeatureCount; ++row) {
    json.begin_array();
    for (int col = 0; col < 6; ++col) json.value(sample.interaction(row, col));
    json.end_array();
  }
  json.end_array();
  json.key("condition_number").value(pseudo_inverse(sample.interaction).condition_number);
  if (r.desired) {
    write_vector(json, "desired_features", r.at_desired.s, names);
    write_vector(json, "error", r.error, names);
    json.key("control").begin_object();
    json.key("interaction_model").value(to_string(o.interaction));
    json.key("gain").value(o.gain);
    json.key("status").value(to_string(r.command.status));
    json.key("condition_number").value(r.command.condition_number);
    json.key("saturation_scale").value(r.command.saturation_scale);
    const char* twist[6] = {"vx", "vy", "vz", "wx", "wy", "wz"};
    json.key("velocity").begin_object();
    for (int k = 0; k < 6; ++k) json.key(twist[k]).value(r.command.velocity(k));
    json.end_object();
    json.end_object();
  }
  json.end_object();
  std::cout << '\n';
}

void write_overlay(const std::string& path, const CameraIntrinsics& camera, const Result& r) {
  const MomentDrawing now{r.current.moments, r.at_current.s(kAlpha), r.current.points};
  MomentDrawing goal;
  cv::Mat background = r.current.image;
  if (r.desired) {
    goal = {r.desired->moments, r.at_desired.s(kAlpha), r.desired->points};
    if (!r.desired->image.empty() && !background.empty()) {
      cv::addWeighted(r.current.image, 0.7, r.desired->image, 0.3, 0.0, background);  // the goal shows through
    }
  }
  if (!cv::imwrite(path, draw_moment_overlay(background, camera, now, r.desired ? &goal : nullptr))) {
    throw DataError{path + ": cannot write overlay image"};
  }
}

int run(const Options& o) {
  const CameraIntrinsics camera = load_camera_intrinsics(o.camera);
  const Result result = compute(o, camera);
  write_json(o, result);
  if (!o.overlay.empty()) write_overlay(o.overlay, camera, result);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  vservo::silence_opencv_log();
  return vservo::hal::run_tool("vs-moments", [&] { return run(parse(argc, argv)); });
}
