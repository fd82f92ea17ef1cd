// The Moving Edges search on images with a known straight step edge.
#include <algorithm>
#include <cmath>

#include <catch2/catch.hpp>
#include <opencv2/imgproc.hpp>

#include "vservo/tracker/moving_edges.hpp"

using namespace vservo::tracker;

namespace {

constexpr double kPi = 3.14159265358979323846;

// Step edge through `point` with unit normal angle φ: `dark` on the −normal side, `bright` on the
// +normal side, each pixel its area fraction (16×16 supersampled), on a 48×48 image centred on (24, 24).
cv::Mat step_image(double px, double py, double phi, double dark, double bright) {
  cv::Mat image(48, 48, CV_8UC1);
  const double c = std::cos(phi), s = std::sin(phi);
  for (int v = 0; v < image.rows; ++v) {
    for (int u = 0; u < image.cols; ++u) {
      int inside = 0;
      for (int j = 0; j < 16; ++j) {
        for (int i = 0; i < 16; ++i) {
          const double x = u - 0.5 + (i + 0.5) / 16.0 - px, y = v - 0.5 + (j + 0.5) / 16.0 - py;
          inside += x * c + y * s > 0.0 ? 1 : 0;
        }
      }
      image.at<unsigned char>(v, u) = cv::saturate_cast<unsigned char>(dark + (bright - dark) * inside / 256.0);
    }
  }
  return image;
}

}  // namespace

TEST_CASE("moving_edge_finds_a_step_edge_to_a_tenth_of_a_pixel") {
  const MovingEdgeMasks masks(5, 180);
  TrackerParameters p;
  p.range = 7;
  double worst = 0.0, sum = 0.0;
  int count = 0;
  for (double phi = 0.0; phi < 2 * kPi; phi += 0.1) {
    for (double shift = -5.0; shift <= 5.0; shift += 0.35) {
      const Eigen::Vector2d normal(std::cos(phi), std::sin(phi));
      const Eigen::Vector2d site(24.0, 24.0);
      const Eigen::Vector2d edge = site + shift * normal;
      const cv::Mat image = step_image(edge.x(), edge.y(), phi, 60, 180);
      const MovingEdgeMatch m = search_moving_edge(image, masks, p, {site, normal, 0.0});
      CAPTURE(phi, shift, m.offset);
      worst = std::max(worst, std::abs(m.offset - shift));
      sum += std::abs(m.offset - shift);
      ++count;
      REQUIRE(m.found);
      REQUIRE(m.contrast > 0.0);  // brighter on the +normal side
    }
  }
  // Integer candidates and a three-point parabola on an exact area-sampled edge: measured worst
  // 0.12 px and mean 0.027 px over this grid of 63 angles × 29 offsets (without the parabola the
  // error reaches 0.5 px); the bounds leave a small margin over the measurement.
  REQUIRE(worst < 0.15);
  REQUIRE(sum / count < 0.04);
}

TEST_CASE("moving_edge_rejects_a_contrast_outside_mu_bounds_and_below_threshold") {
  const MovingEdgeMasks masks(5, 180);
  TrackerParameters p;
  p.range = 5;
  const Eigen::Vector2d site(24.0, 24.0), normal(1.0, 0.0);
  const cv::Mat image = step_image(25.0, 24.0, 0.0, 100, 160);  // contrast about +60
  REQUIRE(search_moving_edge(image, masks, p, {site, normal, 0.0}).found);
  REQUIRE(search_moving_edge(image, masks, p, {site, normal, 55.0}).found);     // ratio 1.1
  REQUIRE_FALSE(search_moving_edge(image, masks, p, {site, normal, -60.0}).found);  // opposite polarity
  REQUIRE_FALSE(search_moving_edge(image, masks, p, {site, normal, 200.0}).found);  // ratio 0.3 < 1 − μ1
  p.threshold = 35.0;  // every candidate above the threshold has a ratio ≥ 1.75 to 20 > 1 + μ2
  REQUIRE_FALSE(search_moving_edge(image, masks, p, {site, normal, 20.0}).found);
  p.threshold = 70.0;
  REQUIRE_FALSE(search_moving_edge(image, masks, p, {site, normal, 0.0}).found);
}

TEST_CASE("moving_edge_outside_the_range_is_not_found") {
  const MovingEdgeMasks masks(5, 180);
  TrackerParameters p;
  p.range = 4;
  const cv::Mat image = step_image(34.0, 24.0, 0.0, 60, 180);  // 10 px away
  REQUIRE_FALSE(search_moving_edge(image, masks, p, {{24.0, 24.0}, {1.0, 0.0}, 0.0}).found);
}

TEST_CASE("mask_index_maps_opposite_normals_to_one_mask_negated") {
  const MovingEdgeMasks masks(5, 180);
  double s1 = 0.0, s2 = 0.0;
  REQUIRE(masks.index_of(0.5, s1) == masks.index_of(0.5 + kPi, s2));
  REQUIRE(s1 == -s2);
  REQUIRE(masks.index_of(kPi - 1e-9, s1) == 0);
  REQUIRE(s1 == -1.0);
}
