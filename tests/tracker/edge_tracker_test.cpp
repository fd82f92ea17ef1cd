// End to end on rendered images of a box whose pose is known exactly: the tracker follows a
// smooth motion, survives a lighting change, and recovers from a frame it cannot explain.
#include <cmath>
#include <cstdio>
#include <vector>

#include <catch2/catch.hpp>

#include "rendered_box.hpp"
#include "vservo/tracker/edge_tracker.hpp"

using namespace vservo;
using namespace vservo::tracker;

namespace {

constexpr double kPi = 3.14159265358979323846;

// A smooth trajectory around a box 0.45 m away that turns enough to show three faces.
Pose<double> trajectory(int frame) {
  const double s = frame / 60.0;
  return test::make_pose(0.03 * std::sin(2 * kPi * s), 0.02 * std::cos(2 * kPi * s) - 0.02, 0.45 + 0.1 * s,
                         0.5 + 0.2 * std::sin(2 * kPi * s), 0.6 + 0.1 * s, 0.3 * s);
}

struct Errors {
  std::vector<double> translation, rotation;
  int lost = 0;
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}
double worst(const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); }

Errors run(const TrackerParameters& parameters, int frames, double (*gain)(int)) {
  const CaoModel model = test::box_model(0.12, 0.10, 0.08);
  const CameraIntrinsics camera = test::test_camera();
  EdgeTracker tracker(model, camera, parameters);
  tracker.initialise(trajectory(0));
  Errors errors;
  for (int k = 0; k < frames; ++k) {
    const Pose<double> truth = trajectory(k);
    const FrameQuality q = tracker.track(test::render_model(model, truth, camera, gain(k)));
    if (q.status != TrackingStatus::ok) ++errors.lost;
    errors.translation.push_back(test::translation_error(tracker.pose(), truth));
    errors.rotation.push_back(test::rotation_error(tracker.pose(), truth));
  }
  return errors;
}

double constant_light(int) { return 1.0; }
double dimming_light(int frame) { return frame < 30 ? 1.0 : 1.0 - 0.02 * (frame - 30); }  // to 0.4

}  // namespace

TEST_CASE("tracker_follows_a_rendered_box_within_the_issue_bounds") {
  TrackerParameters p;
  p.sample_step = 4;
  p.range = 7;
  const Errors e = run(p, 60, constant_light);
  std::printf("box: median %.3f mm %.3f deg, worst %.3f mm %.3f deg\n", 1e3 * median(e.translation),
              median(e.rotation) * 180 / kPi, 1e3 * worst(e.translation), worst(e.rotation) * 180 / kPi);
  // The bounds: median ≤ 2 mm and 0.5°, worst ≤ 5 mm and 1.5°.
  REQUIRE(e.lost == 0);
  REQUIRE(median(e.translation) <= 0.002);
  REQUIRE(median(e.rotation) <= 0.5 * kPi / 180);
  REQUIRE(worst(e.translation) <= 0.005);
  REQUIRE(worst(e.rotation) <= 1.5 * kPi / 180);
}

TEST_CASE("tracker_survives_a_lighting_change_within_mu_bounds") {
  TrackerParameters p;
  p.sample_step = 4;
  p.range = 7;
  const Errors e = run(p, 60, dimming_light);  // 2% darker per frame: within μ1 = 0.5
  REQUIRE(e.lost == 0);
  REQUIRE(worst(e.translation) <= 0.005);
  REQUIRE(worst(e.rotation) <= 1.5 * kPi / 180);
}

TEST_CASE("tracker_reports_a_blank_frame_lost_and_recovers_from_the_last_good_pose") {
  const CaoModel model = test::box_model(0.12, 0.10, 0.08);
  const CameraIntrinsics camera = test::test_camera();
  TrackerParameters p;
  p.sample_step = 4;
  p.range = 7;
  EdgeTracker tracker(model, camera, p);
  tracker.initialise(trajectory(0));
  for (int k = 0; k < 5; ++k) REQUIRE(tracker.track(test::render_model(model, trajectory(k), camera)).status == TrackingStatus::ok);
  const Pose<double> good = tracker.pose();
  // Three frames without the object (the camera covered): no edge to explain, so lost, and the
  // pose stays the last good one.
  const cv::Mat blank(camera.height, camera.width, CV_8UC1, cv::Scalar(90));
  for (int k = 0; k < 3; ++k) {
    const FrameQuality q = tracker.track(blank);
    REQUIRE(q.status == TrackingStatus::lost);
    REQUIRE(test::translation_error(tracker.pose(), good) == 0.0);
  }
  // The object is back, moved on by three frames (within the search range): tracking resumes.
  for (int k = 8; k < 14; ++k) {
    const FrameQuality q = tracker.track(test::render_model(model, trajectory(k), camera));
    REQUIRE(q.status == TrackingStatus::ok);
  }
  REQUIRE(test::translation_error(tracker.pose(), trajectory(13)) < 0.002);
  REQUIRE(test::rotation_error(tracker.pose(), trajectory(13)) < 0.5 * kPi / 180);
}

TEST_CASE("tracker_loses_a_frame_of_the_wrong_object") {
  // A box 30% larger than the model: its edges are out of reach of most sites or inconsistent
  // with one pose, so the frame must not pass as tracked.
  const CaoModel model = test::box_model(0.12, 0.10, 0.08);
  const CaoModel wrong = test::box_model(0.16, 0.13, 0.10);
  const CameraIntrinsics camera = test::test_camera();
  EdgeTracker tracker(model, camera, TrackerParameters{});
  tracker.initialise(trajectory(0));
  REQUIRE(tracker.track(test::render_model(wrong, trajectory(0), camera)).status == TrackingStatus::lost);
}

TEST_CASE("tracker_refuses_invalid_parameters") {
  TrackerParameters p;
  p.mask_count = -3;  // would size the mask table negatively if it were built first
  REQUIRE_THROWS_AS(EdgeTracker(test::box_model(0.1, 0.1, 0.1), test::test_camera(), p), TrackerParameterError);
}
