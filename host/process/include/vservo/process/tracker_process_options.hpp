// What vs-tracker is told on its command line (host/tools/vs_tracker.cpp, docs/hil.md).
#pragma once

#include <string>

namespace vservo::process {

enum class ImageSourceKind { simulated, images, video, camera };

struct TrackerProcessOptions {
  std::string interface = "vcan0";
  bool lockstep = true;       // one image per controller step (simulated time); false: free-running
  std::string scenario;       // required: how to servo (controller section), and the simulated world
  ImageSourceKind source = ImageSourceKind::simulated;
  std::string source_path;    // images: printf pattern; video: file; camera: device index
  std::string camera_model;   // intrinsics YAML for real images (default: the scenario's tracker camera)
  std::string desired_image;  // real images: the image taught at the desired pose
  double rate_hz = 0.0;       // free-running image rate; 0: one image per control period
  int watchdog_periods = 3;   // told to the controller (SetTarget)
  double timeout_s = 10.0;    // how long to wait for the controller before giving up
  int max_iterations = 0;     // 0: the scenario's run.max_iterations
  std::string out;            // log.csv and summary.json; empty: none
  bool display = false;       // a window: current moments in green, desired in blue
  std::string video;          // record the display frames (mp4v)
  bool quiet = false;
};

}  // namespace vservo::process
