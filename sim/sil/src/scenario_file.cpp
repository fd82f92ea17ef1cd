#include "vservo/sil/scenario_file.hpp"

#include <algorithm>
#include <cmath>

#include "vservo/host/camera_section.hpp"
#include "vservo/host/field_reader.hpp"
#include "vservo/host/yaml_file_check.hpp"

namespace vservo::sil {

namespace {

Pose<double> read_pose(FieldReader& r, const std::string& key) {
  if (!r.has(key)) r.fail(key, "is required: [tx, ty, tz, θux, θuy, θuz] in metres and degrees");
  const std::array<double, 6> v = r.numbers<6>(key, {});
  Pose<double> pose = pose_from_vector(v);
  if (!(pose.translation().z() > 0.0)) r.fail(key, "the object origin must be in front of the camera (tz > 0)");
  if (Eigen::Vector3d(v[3], v[4], v[5]).norm() >= 180.0) r.fail(key, "|θu| must be below 180°");
  // An arm's camera works within metres of its object: kilometres are a unit mistake.
  if (!(pose.translation().norm() <= 10.0)) {
    r.fail(key, "the object must be within 10 m of the camera, got " + std::to_string(pose.translation().norm()) + " m");
  }
  return pose;
}

// At most 100 000 points: a file of more is no scenario anyone wrote.
constexpr std::size_t kMaxPointNumbers = 200000;

std::vector<Eigen::Vector2d> read_points(FieldReader& r, const std::string& key, std::size_t min_points) {
  const std::vector<double> flat = r.number_list(key, 2 * min_points, kMaxPointNumbers);
  if (flat.size() % 2 != 0) r.fail(key, "must hold x, y pairs (an even count of numbers)");
  std::vector<Eigen::Vector2d> out;
  for (std::size_t k = 0; k + 1 < flat.size(); k += 2) out.emplace_back(flat[k], flat[k + 1]);
  return out;
}

TextureSpec read_texture(FieldReader r) {
  TextureSpec t;
  t.pattern = static_cast<TexturePattern>(r.choice("pattern", 0, {"none", "blobs", "checkerboard", "image"}));
  // A texel below 0.1 mm is finer than any camera here resolves; above 5 cm it is no texture.
  t.texel_size = r.number("texel_size", t.texel_size, 1e-4, 0.05);
  t.square_size = r.number("square_size", t.square_size, 1e-3, 1.0);
  t.seed = static_cast<std::uint64_t>(r.integer("seed", 1, 0, 2147483647));
  t.file = r.text("file", "");
  if (t.pattern == TexturePattern::image && t.file.empty()) r.fail("file", "is required for pattern image");
  if (t.pattern != TexturePattern::image && !t.file.empty()) r.fail("file", "is for pattern image only");
  if (t.pattern != TexturePattern::checkerboard && r.has("square_size")) {
    r.fail("square_size", "is for pattern checkerboard only");
  }
  if (t.pattern != TexturePattern::blobs && r.has("seed")) r.fail("seed", "is for pattern blobs only");
  if (t.pattern == TexturePattern::checkerboard && r.has("texel_size")) {
    r.fail("texel_size", "is not for pattern checkerboard (its squares are square_size)");
  }
  r.finish();
  return t;
}

ObjectSpec read_object(FieldReader r) {
  ObjectSpec o;
  o.shape = static_cast<ShapeKind>(
      r.choice("shape", 0, {"complex", "rectangle", "ellipse", "polygon", "bitmap"}));
  o.width = r.number("width", o.width, 1e-3, 10.0);
  o.height = r.number("height", o.height, 1e-3, 10.0);
  o.semi_axis_a = r.number("semi_axis_a", o.semi_axis_a, 1e-3, 10.0);
  o.semi_axis_b = r.number("semi_axis_b", o.semi_axis_b, 1e-3, 10.0);
  o.vertices = read_points(r, "vertices", 3);
  if (o.shape == ShapeKind::polygon && o.vertices.empty()) r.fail("vertices", "is required for shape polygon");
  o.bitmap_file = r.text("bitmap_file", "");
  if (o.shape == ShapeKind::bitmap && o.bitmap_file.empty()) r.fail("bitmap_file", "is required for shape bitmap");
  o.bitmap_pixel_size = r.number("bitmap_pixel_size", o.bitmap_pixel_size, 1e-6, 1.0);
  o.grey = r.number("grey", o.grey, 0.0, 255.0);
  if (r.has("texture")) {
    o.texture = read_texture(r.child("texture"));
    if (o.shape == ShapeKind::bitmap) r.fail("texture", "is for polygon shapes (complex, rectangle, ellipse, polygon)");
  }
  r.finish();
  return o;
}

LightingPhase read_lighting(FieldReader r, int min_iteration) {
  LightingPhase l;
  l.from_iteration = r.integer("from_iteration", min_iteration, min_iteration, 10000000);
  l.gain = r.number("gain", 1.0, 0.0, 100.0);
  l.offset = r.number("offset", 0.0, -255.0, 255.0);
  l.ramp_iterations = r.integer("ramp_iterations", 0, 0, 1000000);
  r.finish();
  return l;
}

std::vector<LightingPhase> read_lighting_phases(FieldReader& scene, const std::string& file) {
  const cv::FileNode phases = scene.node("lighting");
  if (phases.empty()) return {LightingPhase{}};
  if (!phases.isSeq()) scene.fail("lighting", "must be a sequence of {from_iteration, gain, offset}");
  std::vector<LightingPhase> out;
  int k = 0;
  for (const cv::FileNode& p : phases) {
    const int min_iteration = out.empty() ? 0 : out.back().from_iteration + 1;
    out.push_back(read_lighting(FieldReader(p, scene.field("lighting[" + std::to_string(k++) + "]"), file),
                                min_iteration));
  }
  if (out.empty()) scene.fail("lighting", "must not be empty");
  out.front().from_iteration = 0;
  return out;
}

OccluderSpec read_occluder(FieldReader r) {
  OccluderSpec o;
  const std::array<double, 3> c = r.numbers<3>("centre", {0.0, 0.0, 0.0});
  o.centre = Eigen::Vector3d(c[0], c[1], c[2]);
  o.width = r.number("width", o.width, 1e-3, 10.0);
  o.height_extent = r.number("length", o.height_extent, 1e-3, 10.0);
  o.angle_deg = r.number("angle_deg", 0.0, -360.0, 360.0);
  o.grey = r.number("grey", o.grey, 0.0, 255.0);
  o.from_iteration = r.integer("from_iteration", 0, 0, 10000000);
  o.to_iteration = r.integer("to_iteration", -1, -1, 10000000);
  r.finish();
  return o;
}

BoardSpec read_board(FieldReader r) {
  BoardSpec b;
  b.from_iteration = r.integer("from_iteration", b.from_iteration, 0, 10000000);
  b.to_iteration = r.integer("to_iteration", b.from_iteration + 50, b.from_iteration + 1, 10000001);
  b.start_u = r.number("start_u", b.start_u, -10000.0, 10000.0);
  b.end_u = r.number("end_u", b.end_u, -10000.0, 10000.0);
  b.width = r.number("width", b.width, 1.0, 100000.0);
  b.top_v = r.number("top_v", b.top_v, -100000.0, 100000.0);
  b.tilt_deg = r.number("tilt_deg", b.tilt_deg, -80.0, 80.0);
  b.depth = r.number("depth", b.depth, 0.01, 10.0);
  r.finish();
  return b;
}

void read_scene(FieldReader r, Scenario& s) {
  s.background = r.number("background", s.background, 0.0, 255.0);
  s.noise_sigma = r.number("noise_sigma", s.noise_sigma, 0.0, 100.0);
  s.lighting = read_lighting_phases(r, s.source);
  if (r.has("desired_lighting")) s.desired_lighting = read_lighting(r.child("desired_lighting"), 0);
  s.desired_frames = r.integer("desired_frames", s.desired_frames, 1, 1000);
  const cv::FileNode occluders = r.node("occluders");
  if (!occluders.empty()) {
    if (!occluders.isSeq()) r.fail("occluders", "must be a sequence");
    int k = 0;
    for (const cv::FileNode& o : occluders) {
      s.occluders.push_back(read_occluder(FieldReader(o, r.field("occluders[" + std::to_string(k++) + "]"), s.source)));
    }
  }
  const cv::FileNode boards = r.node("boards");
  if (!boards.empty()) {
    if (!boards.isSeq()) r.fail("boards", "must be a sequence");
    int k = 0;
    for (const cv::FileNode& b : boards) {
      s.boards.push_back(read_board(FieldReader(b, r.field("boards[" + std::to_string(k++) + "]"), s.source)));
    }
  }
  r.finish();
}

ArmSpec read_arm(FieldReader r) {
  ArmSpec a;
  a.parameters = r.text("parameters", a.parameters);
  if (r.has("home_deg")) {
    const std::array<double, 6> h = r.numbers<6>("home_deg", {});
    a.has_home = true;
    for (int k = 0; k < 6; ++k) a.home_deg(k) = h[static_cast<std::size_t>(k)];
  }
  const std::string home_at = r.text("home_at", "start");
  if (home_at == "desired") {
    a.home_at = ArmHome::at_desired;
  } else if (home_at != "start") {
    r.fail("home_at", "'" + home_at + "': expected start or desired");
  }
  r.finish();
  return a;
}

void read_run(FieldReader r, Scenario& s) {
  s.run = runner::read_run_settings(r);
  s.seed = static_cast<std::uint64_t>(r.integer("seed", 1, 0, 2147483647));
  s.controller_scalar =
      static_cast<ControllerScalar>(r.choice("controller_scalar", 0, {"double", "float", "fixed"}));
  r.finish();
}

PointsSpec read_points_spec(FieldReader r) {
  PointsSpec p;
  p.points = read_points(r, "points", 3);
  p.pixel_noise = r.number("pixel_noise", 0.0, 0.0, 50.0);
  r.finish();
  return p;
}

ModelSpec read_model(FieldReader r) {
  ModelSpec m;
  using sim::scene::SceneObject;
  const std::vector<SceneObject> objects = {SceneObject::box, SceneObject::nonconvex, SceneObject::box_cylinder};
  std::vector<std::string> names(objects.size());
  std::transform(objects.begin(), objects.end(), names.begin(), sim::scene::scene_object_name);
  m.object = objects[static_cast<std::size_t>(r.choice("object", 0, names))];
  m.initialisation_error = r.numbers<6>("initialisation_error", m.initialisation_error);
  for (std::size_t k = 0; k < 3; ++k) {
    if (std::abs(m.initialisation_error[k]) > 0.05) r.fail("initialisation_error", "translations above 5 cm are no initialisation");
    if (std::abs(m.initialisation_error[k + 3]) > 20.0) r.fail("initialisation_error", "rotations above 20° are no initialisation");
  }
  m.tracker_parameters = r.text("tracker_parameters", "");
  r.finish();
  return m;
}

Eigen::Vector3d read_vector(FieldReader& r, const std::string& key, double limit) {
  const std::array<double, 3> v = r.numbers<3>(key, {0.0, 0.0, 0.0});
  Eigen::Vector3d out(v[0], v[1], v[2]);
  if (!(out.cwiseAbs().maxCoeff() <= limit)) r.fail(key, "each component must be within ±" + std::to_string(limit));
  return out;
}

ObjectMotionSpec read_motion(FieldReader r) {
  ObjectMotionSpec m;
  m.kind = static_cast<MotionKind>(r.choice("kind", 0, {"none", "conveyor", "hand"}));
  m.from_iteration = r.integer("from_iteration", 0, 0, 10000000);
  m.velocity = read_vector(r, "velocity", 2.0);
  m.translation_amplitude = read_vector(r, "translation_amplitude", 1.0);
  m.rotation_amplitude_deg = read_vector(r, "rotation_amplitude_deg", 90.0);
  m.period_s = r.number("period_s", m.period_s, 0.1, 1000.0);
  r.finish();
  return m;
}

}  // namespace

Scenario load_scenario(const std::string& path) {
  if (const YamlFileCheck check = check_yaml_file(path); !check.ok) throw ScenarioError(check.error);
  cv::FileStorage fs;
  try {
    if (!fs.open(path, cv::FileStorage::READ | cv::FileStorage::FORMAT_YAML)) {
      throw ScenarioError(path + ": cannot open the scenario file");
    }
  } catch (const cv::Exception& e) {
    throw ScenarioError(path + ": not a readable YAML file (" + e.err + ")");
  } catch (const std::exception& e) {  // not only cv::Exception: yaml_file_check.hpp
    throw ScenarioError(path + ": not a readable YAML file (" + e.what() + ")");
  }
  Scenario s;
  s.source = path;
  FieldReader top(fs.root(), "", path);
  s.name = top.text("name", path);
  s.description = top.text("description", "");
  s.measurement =
      static_cast<MeasurementKind>(top.choice("measurement", 0, {"dense", "points", "pose", "tracked_points"}));
  const bool pose = s.measurement == MeasurementKind::pose;
  if (pose && top.has("object")) top.fail("object", "a pose scenario's object is model.object (a 3D model)");
  if (!pose && top.has("model")) top.fail("model", "is for measurement: pose only");
  s.object = read_object(top.child("object"));
  s.points = read_points_spec(top.child("points"));
  const bool tracked = s.measurement == MeasurementKind::tracked_points;
  if (!tracked && top.has("tracked_points")) top.fail("tracked_points", "is for measurement: tracked_points only");
  if (tracked && top.has("points")) {
    top.fail("points", "is for measurement: points (the projected points); tracked_points has its own section");
  }
  s.tracked_points = measurement::read_tracked_point_settings(top.child("tracked_points"));
  if (tracked && s.object.texture.pattern == TexturePattern::none) {
    top.fail("object.texture", "is required for measurement: tracked_points (a uniform object has no corners inside "
                               "it to detect and match): pattern blobs, checkerboard or image");
  }
  if (!tracked && s.object.texture.pattern != TexturePattern::none) {
    top.fail("object.texture", "is for measurement: tracked_points (a textured object has no uniform grey to binarise)");
  }
  s.model = read_model(top.child("model"));
  s.motion = read_motion(top.child("motion"));
  s.camera = read_camera_section(top.child("camera"), CameraIntrinsics{});
  s.tracker_camera = read_camera_section(top.child("tracker_camera"), s.camera);
  if (pose && s.camera.has_distortion()) {
    top.fail("camera", "the 3D scene renderer of pose scenarios is a pinhole camera: no distortion");
  }
  s.binarization = measurement::read_binarization_settings(top.child("binarization"));
  s.desired_pose = read_pose(top, "desired_pose");
  s.initial_pose = read_pose(top, "initial_pose");
  read_scene(top.child("scene"), s);
  s.controller = runner::read_servo_settings(top.child("controller"));
  s.arm = read_arm(top.child("arm"));
  read_run(top.child("run"), s);
  top.finish();
  if (!pose && !s.boards.empty()) throw ScenarioError(path + ": scene.boards: are for pose scenarios (use scene.occluders)");
  if (pose && !s.occluders.empty()) throw ScenarioError(path + ": scene.occluders: are planar; a pose scenario has scene.boards");
  if (s.object.shape == ShapeKind::bitmap && s.measurement == MeasurementKind::points && s.points.points.empty()) {
    throw ScenarioError(path + ": points.points: is required when a bitmap object is measured as points");
  }
  return s;
}

}  // namespace vservo::sil
