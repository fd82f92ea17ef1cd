#include "vservo/process/tracker_settings.hpp"

#include <array>
#include <iomanip>

#include "vservo/host/camera_section.hpp"
#include "vservo/host/field_reader.hpp"
#include "vservo/host/file_next_to.hpp"
#include "vservo/host/yaml_file_check.hpp"

namespace vservo::process {

namespace {

constexpr std::array<const char*, 15> kInvariantNames = {"auto", "c1", "c2", "c3", "c4", "c5",  "c6", "c7",
                                                         "c8",   "c9", "c10", "sx", "sy", "px", "py"};
constexpr std::array<const char*, 3> kInteractionNames = {"desired", "current", "mean"};

PoseTrackingFiles read_pose_files(FieldReader r, const std::string& settings_file) {
  PoseTrackingFiles f;
  f.model = file_next_to(r.text("model", ""), settings_file);
  f.initial_pose = file_next_to(r.text("initial_pose", ""), settings_file);
  f.desired_pose = file_next_to(r.text("desired_pose", ""), settings_file);
  f.parameters = file_next_to(r.text("parameters", ""), settings_file);
  r.finish();
  return f;
}

void check_measurement(FieldReader& top, const TrackerSettings& s) {
  if (s.measurement != TrackerMeasurement::pose && !(s.controller.desired_depth > 0.0)) {
    top.fail("controller.desired_depth", "is required for moments: the depth Z* of the desired image, metres");
  }
  if (s.measurement == TrackerMeasurement::pose) {
    const char* missing = s.pose.model.empty()          ? "model"
                          : s.pose.initial_pose.empty() ? "initial_pose"
                          : s.pose.desired_pose.empty() ? "desired_pose"
                                                        : nullptr;
    if (missing != nullptr) top.fail(std::string("pose.") + missing, "is required for measurement pose");
  }
}

}  // namespace

TrackerSettings load_tracker_settings(const std::string& path) {
  if (const YamlFileCheck check = check_yaml_file(path); !check.ok) throw SettingsError(check.error);
  cv::FileStorage fs;
  try {
    if (!fs.open(path, cv::FileStorage::READ | cv::FileStorage::FORMAT_YAML)) {
      throw SettingsError(path + ": cannot open the tracker settings file");
    }
  } catch (const cv::Exception& e) {
    throw SettingsError(path + ": not a readable YAML file (" + e.err + ")");
  } catch (const std::exception& e) {  // not only cv::Exception: yaml_file_check.hpp
    throw SettingsError(path + ": not a readable YAML file (" + e.what() + ")");
  }
  TrackerSettings s;
  s.file = path;
  FieldReader top(fs.root(), "", path);
  const std::string camera_file = file_next_to(top.text("camera_file", ""), path);
  if (!camera_file.empty()) s.camera = load_camera_intrinsics(camera_file);
  s.camera = read_camera_section(top.child("camera"), s.camera);
  const int kind = top.choice("measurement", 0, {"dense", "pose", "points", "tracked_points"});
  if (kind == 2) {
    top.fail("measurement", "points: projected points are the simulation's; real images need tracked_points");
  }
  s.measurement = kind == 3 ? TrackerMeasurement::tracked_points : static_cast<TrackerMeasurement>(kind);
  if (s.measurement != TrackerMeasurement::tracked_points && top.has("tracked_points")) {
    top.fail("tracked_points", "is for measurement: tracked_points only");
  }
  s.tracked_points = measurement::read_tracked_point_settings(top.child("tracked_points"));
  s.binarization = measurement::read_binarization_settings(top.child("binarization"));
  s.controller = runner::read_servo_settings(top.child("controller"));
  FieldReader run = top.child("run");
  s.run = runner::read_run_settings(run);
  run.finish();
  s.pose = read_pose_files(top.child("pose"), path);
  top.finish();
  check_measurement(top, s);
  return s;
}

void write_tracker_settings(const TrackerSettings& s, const std::string& comment, std::ostream& out) {
  const CameraIntrinsics& c = s.camera;
  const runner::ServoSettings& k = s.controller;
  out << std::setprecision(17) << std::boolalpha;
  out << "%YAML:1.0\n---\n# " << comment << "\n";
  out << "camera: { px: " << c.px << ", py: " << c.py << ", u0: " << c.u0 << ", v0: " << c.v0 << ", width: " << c.width
      << ", height: " << c.height;
  if (!c.distortion.empty()) {
    out << ", distortion: [";
    for (std::size_t i = 0; i < c.distortion.size(); ++i) out << (i == 0 ? "" : ", ") << c.distortion[i];
    out << "]";
  }
  out << " }\n";
  constexpr std::array<const char*, 3> kMeasurementNames = {"dense", "pose", "tracked_points"};
  out << "measurement: " << kMeasurementNames.at(static_cast<std::size_t>(s.measurement)) << "\n";
  if (s.measurement == TrackerMeasurement::tracked_points) {
    out << "tracked_points: ";
    measurement::write_tracked_point_settings(s.tracked_points, out);
    out << "\n";
  }
  const measurement::BinarizationSettings& b = s.binarization;
  out << "binarization: { mode: " << (b.graded ? "graded" : "binary") << ", threshold: ";
  if (b.otsu) {
    out << "otsu";
  } else {
    out << b.threshold;
  }
  out << ", polarity: " << (b.dark_object ? "dark" : "bright") << " }\n";
  out << "controller:\n  desired_depth: " << k.desired_depth << "\n  gain_at_zero: " << k.gain_at_zero
      << "\n  gain_at_infinity: " << k.gain_at_infinity << "\n  gain_slope: " << k.gain_slope
      << "\n  max_linear_speed: " << k.max_linear_speed << "\n  max_angular_speed: " << k.max_angular_speed
      << "\n  max_condition_number: " << k.max_condition_number
      << "\n  moment_law: " << (k.moment_law == runner::MomentLawChoice::plane_pose ? "plane_pose" : "decoupled")
      << "\n  centro_symmetric: " << k.centro_symmetric;
  if (k.moment_law == runner::MomentLawChoice::decoupled) {
    out << "\n  interaction: " << kInteractionNames.at(static_cast<std::size_t>(k.interaction_model))
        << "\n  first_invariant: " << kInvariantNames.at(static_cast<std::size_t>(k.first_invariant))
        << "\n  second_invariant: " << kInvariantNames.at(static_cast<std::size_t>(k.second_invariant));
  }
  out << "\n  feed_forward: " << k.feed_forward
      << "\n  convergence_threshold: " << k.convergence_threshold << "\n  convergence_steps: " << k.convergence_steps
      << "\n  period_ms: " << k.period_ms << "\n";
  out << "run: { max_iterations: " << s.run.max_iterations << ", stop_when_converged: " << s.run.stop_when_converged
      << ", extra_iterations: " << s.run.extra_iterations << " }\n";
  if (s.measurement == TrackerMeasurement::pose) {
    out << "pose: { model: \"" << s.pose.model << "\", initial_pose: \"" << s.pose.initial_pose
        << "\", desired_pose: \"" << s.pose.desired_pose << "\"";
    if (!s.pose.parameters.empty()) out << ", parameters: \"" << s.pose.parameters << "\"";
    out << " }\n";
  }
}

}  // namespace vservo::process
