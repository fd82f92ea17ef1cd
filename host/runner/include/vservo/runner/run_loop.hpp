// The run loop of every host (vs-sim in one process, vs-tracker and vs-sim over CAN): one image
// after another from the image source, measured, sent to the controller through the connection,
// the controller's step waited for and recorded, until the controller reports convergence (and the
// extra iterations have run), a fault, the iteration limit, the end of the images, or a stop.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "vservo/measurement/measurement.hpp"
#include "vservo/runner/controller_connection.hpp"
#include "vservo/runner/iteration_record.hpp"
#include "vservo/runner/run_summary.hpp"
#include "vservo/source/image_source.hpp"

namespace vservo::runner {

struct RunLoopSettings {
  RunSettings run;
  double period_s = 0.02;  // the run's time per image
  // The true desired pose c*Mo, when a simulation knows it: the records' pose errors are taken
  // against it.
  std::optional<Pose<double>> desired_cMo;
};

class RunLoop {
 public:
  // Observers of every image: the frame, its observation and its record (display, recording).
  using FrameObserver =
      std::function<void(const source::Frame&, const measurement::Observation&, const IterationRecord&)>;

  RunLoop(source::ImageSource& source, measurement::Measurement& measurement, ControllerConnection& controller,
          const RunLoopSettings& settings);

  // One image; false once the run is over (stop_reason() says why).
  bool step();
  // Runs to the end and leaves the controller disabled; `progress` (may be empty) is called after
  // every iteration.
  void run(const std::function<void(const IterationRecord&)>& progress = {});
  void set_frame_observer(FrameObserver observer) { observer_ = std::move(observer); }

  const std::vector<IterationRecord>& records() const { return records_; }
  bool finished() const { return finished_; }
  const std::string& stop_reason() const { return stop_reason_; }
  int converged_at() const { return converged_at_; }
  // The images of the first and last frames (for the pictures of a run).
  const cv::Mat1b& first_image() const { return first_image_; }
  const cv::Mat1b& last_image() const { return last_image_; }
  // Summary of the records: convergence, stop reason, errors, speeds, timing.
  RunSummary summary(const std::string& name) const;

 private:
  bool acquire(source::Frame& frame, IterationRecord& record);
  void send(const measurement::Observation& observation, int images, double measure_ms);
  void finish(const IterationRecord& record);
  void stop(const std::string& reason);

  source::ImageSource* source_;
  measurement::Measurement* measurement_;
  ControllerConnection* controller_;
  RunLoopSettings settings_;
  FrameObserver observer_;
  std::vector<IterationRecord> records_;
  cv::Mat1b first_image_;
  cv::Mat1b last_image_;
  int iteration_ = 0;
  int converged_at_ = -1;  // iteration at which the controller first reported convergence
  bool finished_ = false;
  std::string stop_reason_ = "running";
};

// The reference an operator teaches at the desired pose.
struct TaughtReference {
  measurement::Observation observation;  // moments averaged over the images; a pose is the last one's
  cv::Mat1b image;                       // the first image
  std::optional<double> min_visible_fraction;  // when the source knows it
};

// The observations of `frames` images at the desired pose, their moments averaged (the noise of one
// image would bias s* for the whole run). Throws std::runtime_error when the source ends or the
// object is not found in one of them.
TaughtReference teach_desired(measurement::Measurement& measurement, source::ImageSource& desired_images, int frames);

}  // namespace vservo::runner
