// vs-tracker's settings file (docs/tracker-process.md): how the tracker's camera sees (its
// intrinsics), what it measures (dense moments, discrete moments of points it tracks in the images,
// or the pose of a .cao model), and the servo it asks
// of the controller — the same "camera", "binarization", "controller" and "run" sections as a
// simulation scenario's, so a setup tried in simulation carries over unchanged (vs-sim writes the
// tracker settings of every dense-moment scenario it runs: tracker.yaml in its output folder).
#pragma once

#include <cstdint>
#include <ostream>
#include <string>

#include "vservo/host/camera_intrinsics.hpp"
#include "vservo/measurement/binarization_settings.hpp"
#include "vservo/measurement/tracked_point_settings.hpp"
#include "vservo/runner/servo_settings.hpp"

namespace vservo::process {

enum class TrackerMeasurement : std::uint8_t { dense, pose, tracked_points };

// The pose measurement's files, relative to the settings file's folder when not found as given.
struct PoseTrackingFiles {
  std::string model;         // .cao model of the object
  std::string initial_pose;  // .pos: cMo of the first image (the paper's manual initialisation)
  std::string desired_pose;  // .pos: c*Mo, where the camera is to go
  std::string parameters;    // tracker parameters (YAML, docs/tracker.md); empty: the defaults
};

struct TrackerSettings {
  std::string file;  // where they came from, for messages
  CameraIntrinsics camera;
  TrackerMeasurement measurement = TrackerMeasurement::dense;
  measurement::BinarizationSettings binarization;
  // tracked_points: chosen in the desired image (vs-tracker's --desired-image), tracked in each image.
  measurement::TrackedPointSettings tracked_points = measurement::tracked_point_defaults();
  runner::ServoSettings controller;
  runner::RunSettings run;
  PoseTrackingFiles pose;
};

// Throws SettingsError naming the file and the field.
TrackerSettings load_tracker_settings(const std::string& path);
// The file load_tracker_settings reads back into the same settings (numbers in round-trip form).
void write_tracker_settings(const TrackerSettings& settings, const std::string& comment, std::ostream& out);

}  // namespace vservo::process
