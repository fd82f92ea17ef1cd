// The two frame-to-frame trackers on rendered images of the textured plate, whose motion is known:
// SSD block matching at integer pixels and pyramidal Lucas–Kanade at sub-pixel precision.
#include <limits>

#include <catch2/catch.hpp>
#include <opencv2/imgproc.hpp>

#include "textured_plane.hpp"
#include "vservo/points/corner_detection.hpp"
#include "vservo/points/frame_tracking.hpp"

using namespace vservo;
using points::PointTrack;
using points::TrackLoss;
using points::TrackStatus;

namespace {

const sim::SimCamera kCamera;

cv::Mat1b render_plate(const Pose<double>& cMo, double noise_sigma = 0.0, std::uint64_t frame = 0) {
  return sim::PlanarRenderer(kCamera).render(test::textured_plate_scene(noise_sigma), cMo, frame);
}

// 30 corners of the plate's image, at least 40 px inside the image.
std::vector<cv::Point2f> corners_of(const cv::Mat1b& image) {
  points::CornerDetectionParameters parameters;
  parameters.response = points::CornerResponse::shi_tomasi;
  parameters.max_corners = 30;
  parameters.min_distance_px = 20.0;
  cv::Mat1b mask(image.size(), static_cast<unsigned char>(0));
  mask(cv::Rect(40, 40, image.cols - 80, image.rows - 80)).setTo(255);
  const points::CornerDetection detection = points::detect_corners(image, parameters, mask);
  REQUIRE_FALSE(detection.error);
  REQUIRE(detection.corners.size() == 30);
  return detection.corners;
}

// The content moved by (du, dv) whole pixels: B(u + du, v + dv) = A(u, v).
cv::Mat1b shifted(const cv::Mat1b& image, int du, int dv) {
  cv::Mat1b out;
  const cv::Matx23d shift(1.0, 0.0, du, 0.0, 1.0, dv);
  cv::warpAffine(image, out, shift, image.size(), cv::INTER_NEAREST, cv::BORDER_REPLICATE);
  return out;
}

// The least-SSD integer shift by the definition, every shift of the search area summed by hand.
cv::Point brute_force_ssd_shift(const cv::Mat1b& previous, const cv::Mat1b& next, const cv::Point2f& p, int h,
                                int radius) {
  const cv::Point c(static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y)));
  double least = std::numeric_limits<double>::infinity();
  cv::Point best;
  for (int dv = -radius; dv <= radius; ++dv) {
    for (int du = -radius; du <= radius; ++du) {
      double sum = 0.0;
      for (int j = -h; j <= h; ++j) {
        for (int i = -h; i <= h; ++i) {
          const double d = double(next(c.y + dv + j, c.x + du + i)) - double(previous(c.y + j, c.x + i));
          sum += d * d;
        }
      }
      if (sum < least) least = sum, best = cv::Point(du, dv);
    }
  }
  return best;
}

}  // namespace

TEST_CASE("ssd_recovers_an_integer_shift_exactly") {
  const cv::Mat1b first = render_plate(test::facing_pose(0.5), 1.0, 1);
  const cv::Mat1b second = shifted(first, 3, -5);
  const std::vector<cv::Point2f> start = corners_of(first);
  const std::vector<PointTrack> tracks = points::track_ssd(first, second, start, points::SsdParameters{});
  REQUIRE(tracks.size() == start.size());
  for (std::size_t k = 0; k < tracks.size(); ++k) {
    // Property: the content moved by a whole (3, −5), so one window of the search area is identical
    // to the template (SSD 0) and the point moves by exactly that shift. The margin is the float
    // rounding of adding the shift to a sub-pixel position (a few 1e-5 near 600 px).
    REQUIRE(tracks[k].status == TrackStatus::tracked);
    CHECK(tracks[k].position.x - start[k].x == Approx(3.0).margin(1e-4));
    CHECK(tracks[k].position.y - start[k].y == Approx(-5.0).margin(1e-4));
    CHECK(tracks[k].residual_grey < 0.1F);  // TM_SQDIFF's float sums, 0 in exact arithmetic
    CHECK(tracks[k].quality > 0.99F);
  }
}

TEST_CASE("ssd_finds_the_least_sum_of_squared_differences_of_its_search_area") {
  // A real motion (a sub-pixel translation and a small rotation of the camera): the shift each point
  // gets must be the argmin of the SSD over the whole search area, as summed by hand.
  const cv::Mat1b first = render_plate(test::facing_pose(0.5), 1.0, 1);
  const cv::Mat1b second =
      render_plate(test::pose_of(Eigen::Vector3d(0.0, 0.0, 0.02), Eigen::Vector3d(0.004, -0.002, 0.5)), 1.0, 2);
  const std::vector<cv::Point2f> start = corners_of(first);
  const points::SsdParameters parameters;
  const std::vector<PointTrack> tracks = points::track_ssd(first, second, start, parameters);
  for (std::size_t k = 0; k < tracks.size(); ++k) {
    const cv::Point expected =
        brute_force_ssd_shift(first, second, start[k], parameters.half_window, parameters.search_radius);
    REQUIRE(tracks[k].status == TrackStatus::tracked);
    CHECK(tracks[k].position.x - start[k].x == Approx(expected.x).margin(1e-4));
    CHECK(tracks[k].position.y - start[k].y == Approx(expected.y).margin(1e-4));
  }
}

TEST_CASE("klt_recovers_a_subpixel_shift_within_five_hundredths_of_a_pixel") {
  // The plate facing the camera, the camera moved parallel to it: every point's image moves by the
  // same (px δX / Z, py δY / Z) = (1.37, −0.62) px, a closed-form ground truth.
  const double z = 0.5;
  const cv::Point2f motion(1.37F, -0.62F);
  Pose<double> moved = test::facing_pose(z);
  moved.translation() += Eigen::Vector3d(motion.x * z / kCamera.px, motion.y * z / kCamera.py, 0.0);
  const cv::Mat1b first = render_plate(test::facing_pose(z));
  const cv::Mat1b second = render_plate(moved);
  const std::vector<cv::Point2f> start = corners_of(first);
  const std::vector<PointTrack> tracks = points::track_klt(first, second, start, points::KltParameters{});
  double worst = 0.0;
  for (std::size_t k = 0; k < tracks.size(); ++k) {
    REQUIRE(tracks[k].status == TrackStatus::tracked);
    worst = std::max(worst, test::distance(tracks[k].position - start[k], motion));
    CHECK(tracks[k].forward_backward_px < 0.05F);
  }
  // Property: sub-pixel accuracy. Tolerance 0.05 px: the two images are exactly one translated
  // radiance up to the 8-bit quantisation (½ grey level, 0.001 px over a 21² window), so what
  // remains is LK's own bilinear interpolation of the (pre-smoothed) image and its stopping step
  // (0.01 px); measured worst 0.036 px over the 30 corners (0.060 px without the pre-smoothing).
  INFO("worst " << worst << " px");
  CHECK(worst < 0.05);
}

TEST_CASE("klt_loses_an_occluded_point_and_keeps_the_others") {
  const cv::Mat1b first = render_plate(test::facing_pose(0.5));
  cv::Mat1b second = shifted(first, 2, 1);
  const std::vector<cv::Point2f> start = corners_of(first);
  const cv::Point hidden(static_cast<int>(start[0].x) + 2, static_cast<int>(start[0].y) + 1);
  cv::rectangle(second, cv::Rect(hidden - cv::Point(12, 12), cv::Size(25, 25)), cv::Scalar(90), cv::FILLED);
  const std::vector<PointTrack> tracks = points::track_klt(first, second, start, points::KltParameters{});
  CHECK(tracks[0].status == TrackStatus::lost);
  CHECK(tracks[0].loss != TrackLoss::none);
  CHECK(tracks[0].quality == 0.0F);
  int others = 0;
  for (std::size_t k = 1; k < tracks.size(); ++k) {
    const bool near_occluder = test::distance(start[k], start[0]) < 40.0;
    if (!near_occluder && tracks[k].status == TrackStatus::tracked) ++others;
  }
  int far = 0;
  for (std::size_t k = 1; k < start.size(); ++k) far += test::distance(start[k], start[0]) < 40.0 ? 0 : 1;
  CHECK(others == far);
}

TEST_CASE("ssd_loses_an_occluded_point_a_flat_window_and_a_window_off_the_image") {
  const cv::Mat1b first = render_plate(test::facing_pose(0.5));
  cv::Mat1b second = shifted(first, 2, 1);
  std::vector<cv::Point2f> start = corners_of(first);
  const cv::Point hidden(static_cast<int>(start[0].x) + 2, static_cast<int>(start[0].y) + 1);
  cv::rectangle(second, cv::Rect(hidden - cv::Point(12, 12), cv::Size(25, 25)), cv::Scalar(90), cv::FILLED);
  start.emplace_back(20.0F, 300.0F);  // the plate's dark surround: flat
  start.emplace_back(3.0F, 3.0F);    // the 15 × 15 window leaves the image
  const std::vector<PointTrack> tracks = points::track_ssd(first, second, start, points::SsdParameters{});
  CHECK(tracks[0].loss == TrackLoss::residual);
  CHECK(tracks[start.size() - 2].loss == TrackLoss::flat_window);
  CHECK(tracks[start.size() - 1].loss == TrackLoss::outside_image);
  CHECK(tracks[1].status == TrackStatus::tracked);
}

TEST_CASE("track_points_runs_the_chosen_method_and_validates_only_its_parameters") {
  const cv::Mat1b first = render_plate(test::facing_pose(0.5));
  const cv::Mat1b second = shifted(first, 1, 0);
  const std::vector<cv::Point2f> start = corners_of(first);
  points::FrameTrackingParameters parameters;
  parameters.method = points::TrackingMethod::ssd;
  parameters.klt.window_size = 4;  // invalid, but not used
  CHECK_FALSE(points::validate(parameters));
  CHECK(points::track_points(first, second, start, parameters)[0].status == TrackStatus::tracked);
  parameters.method = points::TrackingMethod::klt;
  REQUIRE(points::validate(parameters));
  CHECK(points::validate(parameters)->field == "KltParameters.window_size");
  // Invalid parameters lose every point rather than throw.
  CHECK(points::track_points(first, second, start, parameters)[0].status == TrackStatus::lost);
  points::SsdParameters ssd;
  ssd.search_radius = 0;
  CHECK(points::validate(ssd)->message == "SsdParameters.search_radius must be within 1..128, got 0.000000");
}

TEST_CASE("klt_leaves_the_two_images_it_tracks_between_as_they_were") {
  // The images are the caller's (const): its frames go on to be recorded, drawn or measured again
  // by another tracker, so the pre-smoothing must work on copies. Both images are tracked between
  // with the default σ = 1 px pre-smoothing, which smoothing either in place would change.
  const cv::Mat1b first = render_plate(test::facing_pose(0.5), 1.0, 1);
  const cv::Mat1b second = shifted(first, 2, 1);
  const cv::Mat1b first_before = first.clone();
  const cv::Mat1b second_before = second.clone();
  const std::vector<cv::Point2f> start = corners_of(first);
  REQUIRE(points::KltParameters{}.presmooth_sigma_px > 0.0);
  const std::vector<PointTrack> tracks = points::track_klt(first, second, start, points::KltParameters{});
  REQUIRE(tracks[0].status == TrackStatus::tracked);
  CHECK(cv::countNonZero(first != first_before) == 0);
  CHECK(cv::countNonZero(second != second_before) == 0);
}
