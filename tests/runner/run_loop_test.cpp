// The host's run loop against scripted parts: an image source of N frames, a measurement that
// finds the object in chosen frames, and a controller connection whose controller answers with a
// scripted state. Pins the stop rules (convergence plus the extra iterations, a fault, the
// iteration limit, the end of the images, a controller that stops answering), what goes on the bus
// for each image (a measurement, then the status frame that ends it: tracking or lost), the pose
// errors against a known desired pose, and the taught reference's average.
#include <set>
#include <vector>

#include <catch2/catch.hpp>

#include "controller_session.hpp"
#include "vservo/hal/loopback_bus.hpp"
#include "vservo/hal/simulated_clock.hpp"
#include "vservo/protocol/sample_assembler.hpp"
#include "vservo/runner/run_loop.hpp"

using namespace vservo;
using protocol::SupervisorState;

namespace {

class CountedFrames final : public source::ImageSource {
 public:
  explicit CountedFrames(int count, bool with_truth = false) : count_(count), with_truth_(with_truth) {}
  bool next(source::Frame& frame) override {
    if (taken_ >= count_) return false;
    frame = source::Frame{};
    frame.index = taken_++;
    frame.image = cv::Mat1b(4, 4, static_cast<uchar>(frame.index));
    if (with_truth_) {
      Pose<double> cMo = Pose<double>::Identity();
      cMo.translation() = Eigen::Vector3d(0.001 * frame.index, 0.0, 0.5);
      frame.true_cMo = cMo;
    }
    return true;
  }
  std::string description() const override { return "counted frames"; }

 private:
  int count_;
  bool with_truth_;
  int taken_ = 0;
};

// Moments of order 0 equal to the frame index + 1; the object is "lost" in the frames listed.
class ScriptedMeasurement final : public measurement::Measurement {
 public:
  explicit ScriptedMeasurement(std::set<int> lost = {}) : lost_(std::move(lost)) {}
  measurement::Observation measure(const source::Frame& frame) override {
    measurement::Observation o;
    o.valid = lost_.count(frame.index) == 0;
    o.moments.m.fill(0.0);
    o.moments.m[0] = frame.index + 1.0;
    o.moments.m[3] = 1e-3;  // m20, m02: a well-formed sample for the encoder
    o.moments.m[5] = 1e-3;
    return o;
  }
  measurement::ObservationKind kind() const override { return measurement::ObservationKind::moments; }
  std::string description() const override { return "scripted"; }

 private:
  std::set<int> lost_;
};

// A controller that converges at image `converge_at`, faults at `fault_at`, stops answering at
// `silent_at` (−1: never); it reads what the host sent on a loopback bus.
class ScriptedController final : public runner::ControllerConnection {
 public:
  ScriptedController() : clock_(0), bus_(clock_), host_(bus_), controller_(bus_), link_(host_, test::kTestKey) {
    session_.open(link_, controller_);
  }
  int converge_at = -1;
  int fault_at = -1;
  int silent_at = -1;
  protocol::FaultCode fault = protocol::FaultCode::none;  // the fault raised at `fault_at`
  int moment_frames = 0;
  std::vector<protocol::TrackingState> statuses;
  bool finished = false;

  ControllerLink& link() override { return link_; }
  void start(const runner::ServoSettings&, double, const measurement::Observation&) override {}
  void note_image(runner::IterationRecord& r) override { r.joints.setConstant(images_); }
  bool after_image() override {
    drain();
    return images_++ != silent_at;
  }
  void note_step(runner::IterationRecord& r) override {
    const int k = images_ - 1;
    r.state = k == fault_at                            ? SupervisorState::fault
              : (converge_at >= 0 && k >= converge_at) ? SupervisorState::converged
                                                       : SupervisorState::servoing;
    if (k == fault_at) r.fault = fault;
  }
  void finish() override { finished = true; }

 private:
  void drain() {
    hal::ReceivedFrame f;
    while (controller_.receive(f)) {
      if (f.frame.id == protocol::id_of(protocol::kMomentSample)) ++moment_frames;
      if (status_rx_.accept(f.frame, counters_) == protocol::SampleEvent::complete) {
        statuses.push_back(static_cast<protocol::TrackingState>(
            static_cast<int>(status_rx_.values()[protocol::kTrackingState])));
      }
    }
  }

  hal::SimulatedClock clock_;
  hal::LoopbackBus bus_;
  hal::LoopbackNode host_;
  hal::LoopbackNode controller_;
  ControllerLink link_;
  test::ControllerSession session_;
  protocol::SampleAssembler<double> status_rx_{protocol::message(protocol::kTrackingStatus), 2, &session_.channel()};
  protocol::ReceiveCounters counters_;
  int images_ = 0;
};

runner::RunLoopSettings settings(int max_iterations, int extra = 0) {
  runner::RunLoopSettings s;
  s.run.max_iterations = max_iterations;
  s.run.extra_iterations = extra;
  return s;
}

}  // namespace

TEST_CASE("run_loop_stops_after_convergence_and_the_extra_iterations") {
  CountedFrames frames(100);
  ScriptedMeasurement measurement;
  ScriptedController controller;
  controller.converge_at = 10;
  runner::RunLoop loop(frames, measurement, controller, settings(100, 5));
  loop.run();
  CHECK(loop.stop_reason() == "converged");
  CHECK(loop.converged_at() == 10);
  CHECK(loop.records().size() == 16);  // images 0..10, then 5 more
  CHECK(loop.summary("x").converged);
  CHECK(controller.finished);  // the controller is left disabled
}

// A controller without the selected moment law (one computing in fixed point): the stop reason
// names the setting that gives it one it has.
TEST_CASE("run_loop_stop_reason_names_the_setting_when_the_law_is_not_offered") {
  CountedFrames frames(100);
  ScriptedMeasurement measurement;
  ScriptedController controller;
  controller.fault_at = 0;
  controller.fault = protocol::FaultCode::law_not_offered;
  runner::RunLoop loop(frames, measurement, controller, settings(100));
  loop.run();
  CHECK(loop.stop_reason() ==
        "fault: moment law not offered (this controller has no plane-pose law: set controller.moment_law: decoupled)");
  CHECK(loop.records().size() == 1);
}

TEST_CASE("run_loop_stops_at_a_fault_and_does_not_call_it_converged") {
  CountedFrames frames(100);
  ScriptedMeasurement measurement;
  ScriptedController controller;
  controller.converge_at = 3;
  controller.fault_at = 7;
  runner::RunLoop loop(frames, measurement, controller, settings(100, 50));
  loop.run();
  CHECK(loop.stop_reason() == "fault: none");
  CHECK(loop.records().size() == 8);
  CHECK_FALSE(loop.summary("x").converged);
}

TEST_CASE("run_loop_stops_at_the_iteration_limit_the_end_of_the_images_or_a_silent_controller") {
  ScriptedMeasurement measurement;
  {
    CountedFrames frames(100);
    ScriptedController controller;
    runner::RunLoop loop(frames, measurement, controller, settings(12));
    loop.run();
    CHECK(loop.stop_reason() == "iteration limit");
    CHECK(loop.records().size() == 12);
  }
  {
    CountedFrames frames(4);
    ScriptedController controller;
    runner::RunLoop loop(frames, measurement, controller, settings(12));
    loop.run();
    CHECK(loop.stop_reason() == "end of counted frames");
    CHECK(loop.records().size() == 4);
  }
  {
    CountedFrames frames(100);
    ScriptedController controller;
    controller.silent_at = 6;
    runner::RunLoop loop(frames, measurement, controller, settings(100));
    loop.run();
    CHECK(loop.stop_reason() == "the controller stopped answering");
    CHECK(loop.records().size() == 6);  // the silent step is not recorded
  }
}

TEST_CASE("run_loop_sends_a_measurement_then_the_status_that_ends_each_image") {
  CountedFrames frames(6);
  ScriptedMeasurement measurement({2, 3});
  ScriptedController controller;
  runner::RunLoop loop(frames, measurement, controller, settings(100));
  loop.run();
  using protocol::TrackingState;
  const std::vector<TrackingState> expected = {TrackingState::tracking, TrackingState::tracking, TrackingState::lost,
                                               TrackingState::lost,     TrackingState::tracking, TrackingState::tracking};
  CHECK(controller.statuses == expected);
  // A MomentSample is several multiplexed frames; none is sent for the two lost images.
  CHECK(controller.moment_frames == 4 * protocol::message(protocol::kMomentSample).frame_count);
  CHECK(loop.records()[2].visible_fraction == 0.0);  // no truth: 1 or 0 from the observation
  CHECK(loop.records()[1].visible_fraction == 1.0);
}

TEST_CASE("run_loop_records_pose_errors_against_the_desired_pose_when_the_source_knows_the_truth") {
  CountedFrames frames(5, true);
  ScriptedMeasurement measurement;
  ScriptedController controller;
  runner::RunLoopSettings s = settings(100);
  Pose<double> desired = Pose<double>::Identity();
  desired.translation() = Eigen::Vector3d(0.0, 0.0, 0.5);
  s.desired_cMo = desired;
  s.period_s = 0.04;
  runner::RunLoop loop(frames, measurement, controller, s);
  loop.run();
  REQUIRE(loop.records().size() == 5);
  for (const runner::IterationRecord& r : loop.records()) {
    CHECK(r.truth_known);
    CHECK(r.translation_error_m == Approx(0.001 * r.iteration).margin(1e-15));  // c*Mc = a pure x shift
    CHECK(r.rotation_error_rad == Approx(0.0).margin(1e-15));
    CHECK(r.time_s == Approx(0.04 * r.iteration));
    CHECK(r.joints(0) == r.iteration);  // the joint state noted at the image
  }
  CHECK(loop.summary("x").final_translation_error_mm == Approx(4.0));
}

TEST_CASE("teach_desired_averages_the_moments_of_its_images") {
  CountedFrames frames(3);
  ScriptedMeasurement measurement;
  const runner::TaughtReference taught = runner::teach_desired(measurement, frames, 3);
  CHECK(taught.observation.moments.m[0] == Approx((1.0 + 2.0 + 3.0) / 3.0));
  CHECK(taught.image(0, 0) == 0);  // the first image
  CHECK_FALSE(taught.min_visible_fraction.has_value());
  CountedFrames short_source(2);
  CHECK_THROWS_AS(runner::teach_desired(measurement, short_source, 3), std::runtime_error);
  CountedFrames lost_source(3);
  ScriptedMeasurement losing({1});
  CHECK_THROWS_AS(runner::teach_desired(losing, lost_source, 3), std::runtime_error);
}
