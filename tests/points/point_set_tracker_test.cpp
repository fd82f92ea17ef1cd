// The point-set tracker on a rendered sequence of the textured plate under camera motion: the same
// points, in the desired order, against their projected ground truth; through a partial occlusion
// (re-acquisition) and a large one (lost, then matched again).
#include <algorithm>
#include <limits>
#include <optional>

#include <catch2/catch.hpp>

#include "textured_plane.hpp"
#include "vservo/points/corner_detection.hpp"
#include "vservo/points/point_set_tracker.hpp"

using namespace vservo;
using points::PointOrigin;
using points::PointSetState;

namespace {

const sim::SimCamera kCamera;
constexpr int kFrames = 30;

// The camera's approach to the desired pose (facing the plate at 0.5 m) from 5 cm off, 5 cm
// farther, turned 9° about the optical axis and tilted by 4–5°: 1–2 px of image motion a frame.
Pose<double> camera_pose(int frame) {
  const double s = static_cast<double>(frame) / (kFrames - 1);
  const Eigen::Vector3d start_rotation(0.07, -0.08, 0.16);
  const Eigen::Vector3d start_translation(0.03, -0.02, 0.55);
  return test::pose_of((1.0 - s) * start_rotation, (1.0 - s) * start_translation + s * Eigen::Vector3d(0, 0, 0.5));
}

struct Sequence {
  sim::PlanarRenderer renderer{kCamera};
  sim::PlanarScene scene = test::textured_plate_scene(1.0);  // σ = 1 grey level of sensor noise
  Pose<double> desired_pose = test::facing_pose(0.5);
  cv::Mat1b desired = renderer.render(scene, desired_pose, 1000);
  std::vector<cv::Point2f> desired_points;
  std::vector<Eigen::Vector2d> plate_points;  // what each desired point shows: the ground truth

  Sequence() {
    points::CornerDetectionParameters corners;
    corners.max_corners = 30;
    corners.min_distance_px = 25.0;
    cv::Mat1b mask(desired.size(), static_cast<unsigned char>(0));
    mask(cv::Rect(160, 125, 320, 230)).setTo(255);  // inside the plate's image, off its outline
    const points::CornerDetection detection = points::detect_corners(desired, corners, mask);
    REQUIRE(detection.corners.size() == 30);
    desired_points = detection.corners;
    plate_points.resize(desired_points.size());
    std::transform(desired_points.begin(), desired_points.end(), plate_points.begin(),
                   [this](const cv::Point2f& p) { return test::plate_point(kCamera, desired_pose, p); });
  }

  points::PointSetTracker tracker(points::TrackingMethod method,
                                  points::TemplateSource templates = points::TemplateSource::predicted_view) const {
    points::PointSetTrackerParameters parameters = points::point_set_defaults(method);
    parameters.templates = templates;
    points::PointSetTrackerCreation created = points::PointSetTracker::create(desired, desired_points, parameters);
    REQUIRE(created.tracker);
    return std::move(*created.tracker);
  }

  std::vector<cv::Point2f> truth(int frame) const {
    std::vector<cv::Point2f> out(plate_points.size());
    std::transform(plate_points.begin(), plate_points.end(), out.begin(),
                   [frame](const Eigen::Vector2d& p) { return test::project(kCamera, camera_pose(frame), p); });
    return out;
  }
};

// The occluder: a grey card 2 cm in front of the plate, for frames [first, last].
sim::PlacedObject card(double width, double height, double x, double y) {
  sim::PlacedObject occluder{sim::rectangle_object(width, height, 90.0), Pose<double>::Identity()};
  occluder.object_M_this.translation() = Eigen::Vector3d(x, y, -0.02);
  return occluder;
}

struct SequenceErrors {
  double worst_measured = 0.0;   // tracked or re-acquired points, every frame
  double worst_after = 0.0;      // the same, after the occlusion
  double worst_predicted = 0.0;  // points given by the homography only
  int predicted = 0;
  int reacquired = 0;
  int lost_frames = 0;
  int matched_frames = 0;
  int last_incomplete_frame = -1;  // the last frame with a point not measured
};

SequenceErrors run(const Sequence& sequence, points::PointSetTracker tracker, int occluded_from = -1,
                   int occluded_to = -1, const std::optional<sim::PlacedObject>& occluder = std::nullopt) {
  SequenceErrors errors;
  for (int frame = 0; frame < kFrames; ++frame) {
    sim::PlanarScene scene = sequence.scene;
    if (occluder && frame >= occluded_from && frame <= occluded_to) scene.others.push_back(*occluder);
    const cv::Mat1b image = sequence.renderer.render(scene, camera_pose(frame), static_cast<std::uint64_t>(frame));
    const points::PointSetFrame result = tracker.track(image);
    REQUIRE(result.pixels.size() == sequence.desired_points.size());
    REQUIRE(result.origins.size() == sequence.desired_points.size());
    errors.matched_frames += result.matched ? 1 : 0;
    if (result.state == PointSetState::lost) {
      ++errors.lost_frames;
      errors.last_incomplete_frame = frame;
      CHECK(!result.reason.empty());
      continue;
    }
    if (!result.all_measured()) errors.last_incomplete_frame = frame;
    const std::vector<cv::Point2f> truth = sequence.truth(frame);
    for (std::size_t k = 0; k < truth.size(); ++k) {
      // Index k against the ground truth of desired point k: a reordered set fails here.
      const double error = test::distance(result.pixels[k], truth[k]);
      if (result.origins[k] == PointOrigin::predicted) {
        errors.worst_predicted = std::max(errors.worst_predicted, error);
        ++errors.predicted;
      } else {
        errors.worst_measured = std::max(errors.worst_measured, error);
        if (frame > occluded_to) errors.worst_after = std::max(errors.worst_after, error);
        errors.reacquired += result.origins[k] == PointOrigin::reacquired ? 1 : 0;
      }
    }
  }
  return errors;
}

}  // namespace

TEST_CASE("point_set_tracker_with_ssd_follows_the_plate_within_a_pixel") {
  const Sequence sequence;
  const SequenceErrors errors = run(sequence, sequence.tracker(points::TrackingMethod::ssd));
  // Property: every point, in every frame, is the image of the plate point it showed in the desired
  // image (measured worst 0.83 px). Tolerance 1 px: integer matching puts a point within ½ px in u
  // and v of where the window's content went (0.71 px diagonally), and the sensor noise of both
  // images can tip a near-½ fraction to the other integer.
  CHECK(errors.lost_frames == 0);
  CHECK(errors.matched_frames == 1);
  CHECK(errors.predicted == 0);
  CHECK(errors.worst_measured < 1.0);
}

TEST_CASE("point_set_tracker_with_klt_follows_the_plate_within_a_fifth_of_a_pixel") {
  const Sequence sequence;
  const SequenceErrors errors = run(sequence, sequence.tracker(points::TrackingMethod::klt));
  // Property: as with SSD (measured worst 0.099 px). Tolerance 0.2 px: a translation is recovered
  // within 0.05 px (frame_tracking_test); here the windows also turn (9°) and scale (10 %) between
  // the predicted view and the image, the desired image's noise is warped into every view, and
  // the predicted view is itself a bilinear resampling.
  CHECK(errors.lost_frames == 0);
  CHECK(errors.matched_frames == 1);
  CHECK(errors.predicted == 0);
  CHECK(errors.worst_measured < 0.2);
  // From the previous image instead (classic frame to frame), Lucas–Kanade's errors add up from
  // image to image: the points still follow, but drift (measured worst 0.49–0.61 px).
  const SequenceErrors previous =
      run(sequence, sequence.tracker(points::TrackingMethod::klt, points::TemplateSource::previous_image));
  CHECK(previous.lost_frames == 0);
  CHECK(previous.worst_measured < 1.0);
}

TEST_CASE("point_set_tracker_leaves_the_images_it_tracks_as_they_were") {
  // A frame is the caller's: the reference taught from it is the image a run's desired picture
  // shows, and another process choosing its points in that picture must see the same pixels.
  // Both methods and template sources, over the matched first frame and a tracked second.
  const Sequence sequence;
  for (const points::TrackingMethod method : {points::TrackingMethod::ssd, points::TrackingMethod::klt}) {
    for (const points::TemplateSource templates :
         {points::TemplateSource::predicted_view, points::TemplateSource::previous_image}) {
      points::PointSetTracker tracker = sequence.tracker(method, templates);
      for (int frame = 0; frame < 2; ++frame) {
        const cv::Mat1b image = sequence.renderer.render(sequence.scene, camera_pose(frame), static_cast<std::uint64_t>(frame));
        const cv::Mat1b before = image.clone();
        REQUIRE(tracker.track(image).state == PointSetState::tracking);
        CHECK(cv::countNonZero(image != before) == 0);
      }
    }
  }
}

TEST_CASE("point_set_tracker_reacquires_occluded_points_and_keeps_the_set_complete") {
  const Sequence sequence;
  for (const points::TrackingMethod method : {points::TrackingMethod::ssd, points::TrackingMethod::klt}) {
    const SequenceErrors errors = run(sequence, sequence.tracker(method), 8, 17, card(0.06, 0.05, 0.04, 0.01));
    const bool ssd = method == points::TrackingMethod::ssd;
    INFO((ssd ? "ssd" : "klt") << ": worst " << errors.worst_measured << " px, after " << errors.worst_after
                               << " px, predicted " << errors.worst_predicted << " px");
    // Properties: the card hides some points (predicted from the others' homography meanwhile), the
    // set is never lost, and from the first frame after the card left every point is measured
    // again, each the image of its own plate point (a reordering would fail the error bounds).
    CHECK(errors.lost_frames == 0);
    CHECK(errors.predicted > 0);
    CHECK(errors.last_incomplete_frame <= 18);
    // After the occlusion, the sequence's bounds. During it, a window partly under the card's edge
    // whose residual stays below the appearance test is pulled by the edge: SSD 1.5 px (measured
    // worst 1.03 px), Lucas–Kanade unchanged (measured 0.099 px).
    CHECK(errors.worst_after < (ssd ? 1.0 : 0.2));
    CHECK(errors.worst_measured < (ssd ? 1.5 : 0.2));
    // A prediction is the homography of 20-odd measured points, extrapolated under the card: within
    // the measurements' own error (measured SSD 0.26 px, KLT 0.015 px).
    CHECK(errors.worst_predicted < (ssd ? 1.0 : 0.2));
  }
}

TEST_CASE("point_set_tracker_is_lost_under_a_large_occlusion_and_matches_again_after") {
  const Sequence sequence;
  const SequenceErrors errors =
      run(sequence, sequence.tracker(points::TrackingMethod::klt), 10, 14, card(0.22, 0.2, 0.02, 0.0));
  // Properties: with most of the plate hidden (frames 10–14) fewer than half the points agree with a
  // homography, so the set is lost — it gives no positions rather than a set of other points; once
  // the card is gone the first image is matched again (ORB) and the same points are tracked.
  CHECK(errors.lost_frames == 5);
  CHECK(errors.matched_frames == 2);
  CHECK(errors.last_incomplete_frame == 14);
  CHECK(errors.worst_measured < 0.2);
}

TEST_CASE("point_set_tracker_create_refuses_bad_input_with_an_error") {
  const cv::Mat1b desired(480, 640, static_cast<unsigned char>(100));
  const std::vector<cv::Point2f> four = {{10, 10}, {100, 10}, {100, 100}, {10, 100}};
  points::PointSetTrackerParameters parameters;
  CHECK(points::PointSetTracker::create(desired, four, parameters).tracker);
  const points::PointSetTrackerCreation three =
      points::PointSetTracker::create(desired, {{10, 10}, {100, 10}, {100, 100}}, parameters);
  CHECK_FALSE(three.tracker);
  CHECK(three.error->field == "desired_points");
  std::vector<cv::Point2f> outside = four;
  outside[2] = {700.0F, 10.0F};
  CHECK(points::PointSetTracker::create(desired, outside, parameters).error->message ==
        "desired_points[2] = (700.000000, 10.000000) is not a pixel of the desired image");
  CHECK(points::PointSetTracker::create(cv::Mat1b(), four, parameters).error->field == "desired_image");
  parameters.min_inlier_fraction = 1.5;
  CHECK(points::PointSetTracker::create(desired, four, parameters).error->field ==
        "PointSetTrackerParameters.min_inlier_fraction");
  parameters = {};
  parameters.tracking.method = points::TrackingMethod::ssd;
  parameters.tracking.ssd.half_window = 0;
  CHECK(points::PointSetTracker::create(desired, four, parameters).error->field == "SsdParameters.half_window");
}

TEST_CASE("point_set_tracker_says_lost_when_the_object_is_not_in_the_image") {
  const Sequence sequence;
  points::PointSetTracker tracker = sequence.tracker(points::TrackingMethod::klt);
  const points::PointSetFrame frame = tracker.track(cv::Mat1b(480, 640, static_cast<unsigned char>(30)));
  CHECK(frame.state == PointSetState::lost);
  CHECK(frame.count(PointOrigin::lost) == 30);
  CHECK_FALSE(frame.reason.empty());
}
