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
#include "vservo/runner/servo_settings.hpp"

namespace vservo::sil {

enum class ShapeKind : std::uint8_t { complex, rectangle, ellipse, polygon, bitmap };
enum class MeasurementKind : std::uint8_t { dense, points };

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
};

// Discrete moments (paper §2.3): the tracked image points of the object.
struct PointsSpec {
  std::vector<Eigen::Vector2d> points;  // object frame, metres; empty: the object's polygon vertices
  double pixel_noise = 0.0;             // standard deviation of each coordinate, pixels
};

// The global lighting of the images from `from_iteration` on: I' = gain·I + offset.
struct LightingPhase {
  int from_iteration = 0;
  double gain = 1.0;
  double offset = 0.0;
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

struct ArmSpec {
  std::string parameters = "viper850";  // built-in name or a parameters file (hal/simulated_arm/viper850.yaml)
  bool has_home = false;                // false: the arm's ready configuration
  Eigen::Matrix<double, 6, 1> home_deg = Eigen::Matrix<double, 6, 1>::Zero();
};

struct Scenario {
  std::string name;
  std::string description;
  std::string source;  // the file it came from, for messages

  ObjectSpec object;
  MeasurementKind measurement = MeasurementKind::dense;
  PointsSpec points;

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

  ControllerSpec controller;
  ArmSpec arm;
  runner::RunSettings run;
  std::uint64_t seed = 1;  // of the image noise and the point tracker's noise (the file's run.seed)

  // Ẑ* as the controller is told it.
  double told_desired_depth() const;
  // The lighting phase of iteration k.
  const LightingPhase& lighting_at(int iteration) const;
};

// A pose in a scenario file: [tx, ty, tz, θux, θuy, θuz], metres and degrees (the θu vector of
// REFERENCE.md's .pos files, in degrees for people).
Pose<double> pose_from_vector(const std::array<double, 6>& translation_and_theta_u_deg);

}  // namespace vservo::sil
