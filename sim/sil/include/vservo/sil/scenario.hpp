// A closed-loop experiment, as a scenario file describes it (docs/scenarios.md, field by field):
// the object and how it is measured, the true camera and the one the tracker believes in, the
// desired and initial camera poses, what the controller is told (possibly wrong), the lighting per
// phase, noise, the arm, and how long to run.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "vservo/common/se3.hpp"
#include "vservo/host/camera_intrinsics.hpp"
#include "vservo/measurement/binarization_settings.hpp"
#include "vservo/measurement/tracked_point_settings.hpp"
#include "vservo/runner/servo_settings.hpp"
#include "vservo/sil/controller_scalar.hpp"
#include "vservo/sim/scene/object_catalogue.hpp"

namespace vservo::sil {

enum class ShapeKind : std::uint8_t { complex, rectangle, ellipse, polygon, bitmap };
// dense: moments of the binarised image (§2.2); points: discrete moments of the object's points
// projected with noise (a simulated tracker); tracked_points: discrete moments of points tracked
// in the rendered images by host/points (§2.3); pose: the edge tracker's pose of a 3D model (§3).
enum class MeasurementKind : std::uint8_t { dense, points, pose, tracked_points };

// The known 3D object of a pose scenario (paper §3): one of the textured models of the 3D scene
// renderer, tracked by the model-based edge tracker from an operator's initial pose.
struct ModelSpec {
  sim::scene::SceneObject object = sim::scene::SceneObject::box;
  // The operator's initialisation error: the tracker starts at (true cMo) · this offset, in the
  // scenario's pose units [tx, ty, tz, θux, θuy, θuz] (m, degrees); zero: exact.
  std::array<double, 6> initialisation_error{};
  std::string tracker_parameters;  // a tracker parameters file (docs/tracker.md); empty: the defaults
};

// A board (a hand, a tool) held in front of the camera of a pose scenario, parallel to the image
// plane, sliding across the image: its leading edge goes from column start_u to end_u between
// from_iteration and to_iteration, and it is gone outside them.
struct BoardSpec {
  int from_iteration = 0;
  int to_iteration = 0;
  double start_u = 700.0;  // pixels, at from_iteration
  double end_u = -200.0;   // pixels, at to_iteration
  double width = 120.0;    // pixels along the rows
  double top_v = 120.0;    // its top edge's row
  double tilt_deg = 10.0;  // of its leading edge from the vertical
  double depth = 0.2;      // metres from the camera
};

// How the object moves in the world once the servo is under way: not at all, on a conveyor at a
// constant velocity, or carried by hand (a smooth motion in translation and rotation, periodic per
// axis, ramped in over its first period so that it starts at rest).
enum class MotionKind : std::uint8_t { none, conveyor, hand };

struct ObjectMotionSpec {
  MotionKind kind = MotionKind::none;
  int from_iteration = 0;  // the object is still before it
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();           // conveyor: m/s, in the arm's base frame
  Eigen::Vector3d translation_amplitude = Eigen::Vector3d::Zero();  // hand: metres, base frame
  Eigen::Vector3d rotation_amplitude_deg = Eigen::Vector3d::Zero(); // hand: about the object's own axes
  double period_s = 4.0;  // hand: of the slowest axis (the others at 2/3 and 1/2 of it)
};

// The grey-level texture drawn on a planar object (sim/planar/planar_texture.hpp), which gives a
// tracked_points measurement its corners: random blobs, a checkerboard, or an image file, over the
// object's bounding box (blobs, checkerboard) or centred on its origin (image).
enum class TexturePattern : std::uint8_t { none, blobs, checkerboard, image };

struct TextureSpec {
  TexturePattern pattern = TexturePattern::none;
  double texel_size = 0.002;    // metres per texel (blobs, image)
  double square_size = 0.02;    // checkerboard: metres per square
  std::uint64_t seed = 1;       // blobs
  std::string file;             // image: relative to the scenario file
};

struct ObjectSpec {
  ShapeKind shape = ShapeKind::complex;
  double width = 0.2;   // rectangle: metres
  double height = 0.1;  // rectangle
  double semi_axis_a = 0.1;  // ellipse: metres
  double semi_axis_b = 0.05;
  std::vector<Eigen::Vector2d> vertices;  // polygon: object frame, metres
  std::string bitmap_file;                // bitmap: a binary image, non-zero = object
  double bitmap_pixel_size = 0.001;       // bitmap: metres per bitmap pixel
  double grey = 220.0;                    // object grey level before lighting
  TextureSpec texture;                    // none: uniform `grey`
};

// Discrete moments (paper §2.3): the tracked image points of the object.
struct PointsSpec {
  std::vector<Eigen::Vector2d> points;  // object frame, metres; empty: the object's polygon vertices
  double pixel_noise = 0.0;             // standard deviation of each coordinate, pixels
};

// The global lighting of the images from `from_iteration` on: I' = gain·I + offset, reached from
// the previous phase's gain and offset linearly over `ramp_iterations` (0: at once).
struct LightingPhase {
  int from_iteration = 0;
  double gain = 1.0;
  double offset = 0.0;
  int ramp_iterations = 0;
};

// Another planar object (an occluder in front, a distractor beside): a rectangle given in the
// object's frame (its centre and rotation), at height `height` above the object plane (toward the
// camera when positive), from `from_iteration` to `to_iteration` (−1: to the end).
struct OccluderSpec {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // object frame, metres
  double width = 0.05;
  double height_extent = 0.05;
  double angle_deg = 0.0;  // about the object's z
  double grey = 30.0;
  int from_iteration = 0;
  int to_iteration = -1;
};

// The host's sections of a scenario, read as a tracker's settings file reads them.
using BinarizationSpec = measurement::BinarizationSettings;
using ControllerSpec = runner::ServoSettings;

// Which camera pose the arm's home configuration holds: the scenario's initial pose (the arm starts
// at home, the object placed in front of it), or its desired pose (the configuration the reference
// is taught in, as an integrator installs a cell; the arm starts where inverse kinematics from home
// reaches the initial pose).
enum class ArmHome { at_start, at_desired };

struct ArmSpec {
  std::string parameters = "viper850";  // built-in name or a parameters file (hal/simulated_arm/viper850.yaml)
  bool has_home = false;                // false: the arm's ready configuration
  Eigen::Matrix<double, 6, 1> home_deg = Eigen::Matrix<double, 6, 1>::Zero();
  ArmHome home_at = ArmHome::at_start;
};

struct Scenario {
  std::string name;
  std::string description;
  std::string source;  // the file it came from, for messages

  ObjectSpec object;
  MeasurementKind measurement = MeasurementKind::dense;
  PointsSpec points;
  measurement::TrackedPointSettings tracked_points = measurement::tracked_point_defaults();
  ModelSpec model;  // measurement pose: the 3D object and its tracker

  CameraIntrinsics camera;          // the true camera that renders the images
  CameraIntrinsics tracker_camera;  // the model the tracker computes moments with (may be wrong)
  BinarizationSpec binarization;

  Pose<double> desired_pose = Pose<double>::Identity();  // c*Mo
  Pose<double> initial_pose = Pose<double>::Identity();  // c0Mo

  double background = 30.0;    // grey level
  double noise_sigma = 0.0;    // grey levels, Gaussian, per pixel
  std::vector<LightingPhase> lighting{LightingPhase{}};  // of the servo images, by iteration
  LightingPhase desired_lighting;                        // of the desired image
  int desired_frames = 10;  // images averaged into the desired moments
  std::vector<OccluderSpec> occluders;
  std::vector<BoardSpec> boards;  // pose scenarios: boards passing in front of the camera
  ObjectMotionSpec motion;

  ControllerSpec controller;
  ArmSpec arm;
  runner::RunSettings run;
  std::uint64_t seed = 1;  // of the image noise and the point tracker's noise (the file's run.seed)
  ControllerScalar controller_scalar = ControllerScalar::double_precision;  // run.controller_scalar

  // Ẑ* as the controller is told it.
  double told_desired_depth() const;
  // The lighting of iteration k: its phase's, or on the way there during the phase's ramp.
  LightingPhase lighting_at(int iteration) const;
  // The time of iteration k: k control periods.
  double time_at(int iteration) const { return iteration * controller.period_ms * 1e-3; }
};

// A pose in a scenario file: [tx, ty, tz, θux, θuy, θuz], metres and degrees (the θu vector of
// REFERENCE.md's .pos files, in degrees for people).
Pose<double> pose_from_vector(const std::array<double, 6>& translation_and_theta_u_deg);

}  // namespace vservo::sil
