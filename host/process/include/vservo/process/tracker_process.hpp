// The host tracker as a process (vs-tracker, issue 5): it configures and enables the controller
// over SocketCAN, then measures one image per period and sends its moments, until the controller
// reports convergence (and the scenario's extra iterations have run), a fault, or the iteration
// limit. It talks to the controller only over the bus.
//
// Images: the scenario's simulated camera renders the scene at the camera pose the controller's
// JointPosition telemetry gives (forward kinematics of the scenario's arm; the object is placed,
// as in the SIL loop, where the initial pose puts it in front of the camera at the first joint
// state received), or a real source (image sequence, video, camera) is measured as it comes.
// Lockstep: after each image, wait for the controller's step (its next JointPosition), so the
// next image is rendered after that step's motion — the order of the one-process SIL loop.
// Free-running: one image every 1/rate seconds at the newest joint state.
#pragma once

#include <cstdio>
#include <memory>
#include <vector>

#include <opencv2/videoio.hpp>

#include "vservo/hal/socketcan_bus.hpp"
#include "vservo/host/controller_link.hpp"
#include "vservo/process/image_source.hpp"
#include "vservo/process/tracker_process_options.hpp"
#include "vservo/sil/iteration_record.hpp"
#include "vservo/sil/run_summary.hpp"
#include "vservo/sil/scenario.hpp"
#include "vservo/sil/simulated_tracker.hpp"
#include "vservo/hal/arm_kinematics.hpp"

namespace vservo::process {

// One image's timing, for the latency figures (docs/benchmarks.md).
struct ImageTiming {
  double image_time_s = 0.0;  // CLOCK_REALTIME when the image was ready (candump's clock)
  double measure_ms = 0.0;    // moments of that image
};

class TrackerProcess {
 public:
  // Loads the scenario, opens the interface, takes the desired image; throws std::runtime_error
  // saying what failed.
  explicit TrackerProcess(const TrackerProcessOptions& options);
  ~TrackerProcess();
  TrackerProcess(const TrackerProcess&) = delete;
  TrackerProcess& operator=(const TrackerProcess&) = delete;

  // Runs to the end; returns 0 when the controller converged, 3 when it did not.
  int run();
  sil::RunSummary summary() const;

 private:
  void start_controller();
  bool wait_for_telemetry(int joint_positions_after, double timeout_s);
  bool acquire(int iteration, sil::IterationRecord& record, sil::Measurement& measurement);
  void send_measurement(const sil::Measurement& m, int iteration, double measure_ms);
  bool finished(const sil::IterationRecord& record);
  void show(const sil::Measurement& m);
  void write_outputs() const;
  // One line "vs-tracker: …" on stderr unless quiet; `format` is always a literal of this class.
  template <typename... Args>
  void log(const char* format, Args... args) const {
    if (options_.quiet) return;
    std::fputs("vs-tracker: ", stderr);
    std::fprintf(stderr, format, args...);  // NOLINT(cert-err33-c): a log line that fails is no reason to stop
    std::fputc('\n', stderr);
  }

  TrackerProcessOptions options_;
  sil::Scenario scenario_;
  sil::SimulatedTracker simulated_;
  hal::ArmKinematics kinematics_;
  std::unique_ptr<VideoSource> video_;
  hal::SocketCanBus bus_;
  std::unique_ptr<ControllerLink> link_;
  sil::Measurement desired_;
  Pose<double> base_M_object_ = Pose<double>::Identity();
  bool object_placed_ = false;
  std::vector<sil::IterationRecord> records_;
  std::vector<ImageTiming> timings_;
  cv::VideoWriter recorder_;
  int max_iterations_ = 0;
  int converged_at_ = -1;
  std::string stop_reason_ = "running";
  protocol::SupervisorState logged_state_ = protocol::SupervisorState::idle;
};

}  // namespace vservo::process
