// Harris and Shi–Tomasi corners on rendered images whose corners are known in closed form.
#include <limits>

#include <catch2/catch.hpp>

#include "textured_plane.hpp"
#include "vservo/points/corner_detection.hpp"

using namespace vservo;
using points::CornerDetectionParameters;
using points::CornerResponse;

namespace {

// A 10 × 8 checkerboard of 2 cm squares (16 texels each: 1.5 px a texel at 0.42 m, magnified),
// tilted, so that the inner corners' images are not on the pixel grid: 9 × 7 = 63 inner corners.
struct RenderedBoard {
  sim::SimCamera camera;
  Pose<double> cMo = test::pose_of(Eigen::Vector3d(0.25, -0.15, 0.3), Eigen::Vector3d(0.004, -0.003, 0.42));
  cv::Mat1b image;
  std::vector<cv::Point2f> inner_corners;

  RenderedBoard() {
    sim::PlanarScene scene;
    const sim::PlanarTexture board = sim::checkerboard_texture(10, 8, 0.02);
    scene.object = sim::textured_rectangle_object(board);
    image = sim::PlanarRenderer(camera).render(scene, cMo);
    for (int i = 1; i < 10; ++i) {
      for (int j = 1; j < 8; ++j) {
        inner_corners.push_back(test::project(camera, cMo, Eigen::Vector2d((i - 5) * 0.02, (j - 4) * 0.02)));
      }
    }
  }
};

double nearest(const std::vector<cv::Point2f>& found, const cv::Point2f& truth) {
  double best = std::numeric_limits<double>::infinity();
  for (const cv::Point2f& p : found) best = std::min(best, test::distance(p, truth));
  return best;
}

}  // namespace

TEST_CASE("detect_corners_finds_every_inner_checkerboard_corner_within_half_a_pixel") {
  const RenderedBoard board;
  for (const CornerResponse response : {CornerResponse::harris, CornerResponse::shi_tomasi}) {
    CornerDetectionParameters parameters;
    parameters.response = response;
    parameters.max_corners = 200;
    parameters.min_distance_px = 8.0;  // the squares are 20–35 px: corners are farther apart
    const points::CornerDetection detection = points::detect_corners(board.image, parameters);
    REQUIRE_FALSE(detection.error);
    double worst = 0.0;
    for (const cv::Point2f& truth : board.inner_corners) worst = std::max(worst, nearest(detection.corners, truth));
    // Property: every inner corner of the rendered board is found. Tolerance 0.5 px: the image is
    // exact (area-sampled outline, bilinear texture of 1.5 px texels, symmetric about the corner),
    // so cornerSubPix's orthogonality condition holds at the true corner up to the texture's
    // interpolation; measured worst 0.10 px (Harris and Shi–Tomasi alike).
    INFO("response " << static_cast<int>(response) << ", worst " << worst << " px");
    CHECK(worst < 0.5);
  }
}

TEST_CASE("detect_corners_without_subpixel_is_within_the_pixel_grid") {
  const RenderedBoard board;
  CornerDetectionParameters parameters;
  parameters.max_corners = 200;
  parameters.min_distance_px = 8.0;
  parameters.subpixel = false;
  const points::CornerDetection detection = points::detect_corners(board.image, parameters);
  REQUIRE_FALSE(detection.error);
  double worst = 0.0;
  for (const cv::Point2f& truth : board.inner_corners) worst = std::max(worst, nearest(detection.corners, truth));
  // Integer maxima of the response: the rounding to a pixel (up to 0.71 px) plus the discrete
  // response's peak, which the blocks' one-sided 3 × 3 sums and the tilt move by up to a pixel
  // along each axis: 2 px (measured worst 1.58 px). Sub-pixel refinement is what brings it under ½ px.
  CHECK(worst < 2.0);
  for (const cv::Point2f& p : detection.corners) {
    CHECK(p.x == std::floor(p.x));
    CHECK(p.y == std::floor(p.y));
  }
}

TEST_CASE("detect_corners_returns_an_error_naming_the_bad_field") {
  const cv::Mat1b image(100, 100, static_cast<unsigned char>(0));
  CornerDetectionParameters parameters;
  parameters.block_size = 4;
  const points::CornerDetection even = points::detect_corners(image, parameters);
  REQUIRE(even.error);
  CHECK(even.error->field == "CornerDetectionParameters.block_size");
  CHECK(even.error->message == "CornerDetectionParameters.block_size must be odd and within 3..31, got 4");
  CHECK(even.corners.empty());
  parameters = {};
  parameters.harris_k = 0.3;
  REQUIRE(points::validate(parameters));
  CHECK(points::validate(parameters)->field == "CornerDetectionParameters.harris_k");
  parameters = {};
  parameters.max_corners = 0;
  CHECK(points::validate(parameters)->message == "CornerDetectionParameters.max_corners must be at least 1, got 0");
  parameters = {};
  parameters.quality_level = std::numeric_limits<double>::quiet_NaN();
  CHECK(points::validate(parameters)->field == "CornerDetectionParameters.quality_level");
  CHECK(points::detect_corners(cv::Mat1b(), CornerDetectionParameters{}).error->field == "image");
  CHECK_FALSE(points::validate(CornerDetectionParameters{}));
}
