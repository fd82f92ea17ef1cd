// Graded (sub-pixel) dense moments: the one-pass computation equals the layer-cake mean of the
// binary moments over the band's thresholds and the grey-level weighted integral computed pixel by
// pixel; the levels found from the histogram sit inside the
// background and object levels by the stated noise margin; and on an anti-aliased image of a
// polygon they are far closer to its exact moments than binary moments are.
#include "vservo/host/graded_moments.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <vector>

#include <catch2/catch.hpp>
#include <opencv2/imgproc.hpp>

#include "vservo/common/polygon_moments.hpp"
#include "vservo/sim/polygon_rasterizer.hpp"

namespace vservo {
namespace {

CameraIntrinsics camera_for(int width, int height) {
  CameraIntrinsics c;
  c.px = 610.0;  // px != py and an off-centre principal point, so that mixing x and y shows
  c.py = 590.0;
  c.u0 = 0.5 * width + 7.25;
  c.v0 = 0.5 * height - 3.5;
  c.width = width;
  c.height = height;
  return c;
}

// ∬ w(I) x^i y^j over each pixel square, summed: the definition, one pixel at a time.
MomentSet<double> weighted_reference(const cv::Mat1b& gray, const CameraIntrinsics& c, const GradedBinarization& g) {
  MomentSet<double> out;
  for (int v = 0; v < gray.rows; ++v) {
    for (int u = 0; u < gray.cols; ++u) {
      double w = std::clamp((gray(v, u) - g.low) / double(g.high - g.low), 0.0, 1.0);
      if (g.polarity == ObjectPolarity::dark) w = 1.0 - w;
      if (w == 0.0) continue;
      const double xa = c.normalised_x(u - 0.5), xb = c.normalised_x(u + 0.5);
      const double ya = c.normalised_y(v - 0.5), yb = c.normalised_y(v + 0.5);
      for_each_moment(kMaxMomentOrder, [&](int i, int j, int index) {
        const double sx = (std::pow(xb, i + 1) - std::pow(xa, i + 1)) / (i + 1);
        const double sy = (std::pow(yb, j + 1) - std::pow(ya, j + 1)) / (j + 1);
        out.m[static_cast<std::size_t>(index)] += w * sx * sy;
      });
    }
  }
  return out;
}

// The definition of graded moments as the mean of the binary moments over t = low … high − 1.
MomentSet<double> layer_cake(const DenseMomentEngine& engine, const cv::Mat& gray, const GradedBinarization& g) {
  MomentSet<double> sum;
  for (int t = g.low; t < g.high; ++t) {
    const MomentSet<double> layer = engine.compute(gray, Binarization{t, g.polarity});
    for (std::size_t k = 0; k < sum.m.size(); ++k) sum.m[k] += layer.m[k];
  }
  for (double& m : sum.m) m /= g.high - g.low;
  return sum;
}

// A quadrilateral with exact area coverage (supersampled 16 × 16 per pixel), grey levels
// background + coverage · (object − background), plus Gaussian noise of `sigma` levels.
cv::Mat1b antialiased_quadrilateral(cv::Size size, const std::vector<cv::Point2d>& corners, double background,
                                    double object, double sigma, std::uint64_t seed) {
  constexpr int kSub = 16;
  cv::Mat1b big(size.height * kSub, size.width * kSub, uchar{0});
  std::vector<cv::Point2d> scaled;  // fine-grid centres ((u + ½)/kSub − ½, …) of the coarse grid
  for (const auto& p : corners) scaled.emplace_back((p.x + 0.5) * kSub - 0.5, (p.y + 0.5) * kSub - 0.5);
  sim::rasterize_polygon(big, scaled, 255);
  cv::Mat coverage;
  cv::resize(big, coverage, size, 0, 0, cv::INTER_AREA);
  cv::Mat1f levels;
  coverage.convertTo(levels, CV_32F, (object - background) / 255.0, background);
  cv::Mat1f noise(size);
  cv::RNG rng(seed);
  rng.fill(noise, cv::RNG::NORMAL, 0.0, sigma);
  cv::Mat1b gray;
  cv::Mat(levels + noise).convertTo(gray, CV_8U);  // rounds and saturates
  return gray;
}

// The largest |Δm_ij| / |m_ij| over the moments up to order 6.
double worst_relative_difference(const MomentSet<double>& a, const MomentSet<double>& reference) {
  double worst = 0.0;
  for (std::size_t k = 0; k < reference.m.size(); ++k) {
    worst = std::max(worst, std::abs(a.m[k] - reference.m[k]) / std::abs(reference.m[k]));
  }
  return worst;
}

// |Δm_ij| in units of m00 · R^(i+j), R the largest |x| or |y| of the object: a moment that
// happens to be near zero (m11 of a near-symmetric shape) does not inflate the comparison.
double scaled_difference(const MomentSet<double>& a, const MomentSet<double>& b, int i, int j, double radius) {
  const auto k = static_cast<std::size_t>(moment_index(i, j));
  return std::abs(a.m[k] - b.m[k]) / (b.m[0] * std::pow(radius, i + j));
}

}  // namespace

TEST_CASE("graded_moments_equal_the_grey_level_weighted_integral") {
  const CameraIntrinsics camera = camera_for(97, 61);  // odd sizes: chunk and word tails
  cv::Mat1b gray(camera.height, camera.width);
  cv::randu(gray, 0, 256);
  const DenseMomentEngine engine(camera);
  for (const ObjectPolarity polarity : {ObjectPolarity::bright, ObjectPolarity::dark}) {
    for (const auto& levels : {std::pair{40, 200}, std::pair{0, 255}, std::pair{127, 128}}) {
      const GradedBinarization g{levels.first, levels.second, polarity};
      const MomentSet<double> graded = graded_dense_moments(engine, gray, g);
      const MomentSet<double> reference = weighted_reference(gray, camera, g);
      for_each_moment(kMaxMomentOrder, [&](int i, int j, int index) {
        INFO("m" << i << j << " levels " << g.low << ".." << g.high);
        // Both sum the same terms in another order; the moments of a random image are sums of
        // ~6000 terms of either sign, so 1e-9 relative (far above 6000 ε) unless one cancels to
        // near zero, hence the absolute floor at 1e-12 of m00.
        const double diff = std::abs(graded.m[static_cast<std::size_t>(index)] - reference.m[static_cast<std::size_t>(index)]);
        CHECK(diff <= 1e-9 * std::abs(reference.m[static_cast<std::size_t>(index)]) + 1e-12 * reference.m[0]);
      });
    }
  }
}

TEST_CASE("graded_moments_equal_the_layer_cake_mean_of_binary_moments") {
  struct Scene {
    const char* name;
    cv::Size size;  // widths not multiples of 64: word and chunk tails
    std::vector<cv::Point2d> corners;
    double background, object;
    bool crosses_right_edge = false;
  };
  const std::vector<Scene> scenes = {
      {"bright", {641, 479}, {{171.3, 132.8}, {473.9, 160.2}, {451.4, 350.6}, {158.7, 331.1}}, 30.0, 210.0},
      {"dark", {641, 479}, {{171.3, 132.8}, {473.9, 160.2}, {451.4, 350.6}, {158.7, 331.1}}, 220.0, 40.0},
      {"last column", {333, 227}, {{150.4, 40.3}, {360.0, 61.7}, {352.2, 190.1}, {141.6, 170.8}}, 25.0, 200.0, true},
  };
  std::uint64_t seed = 11;
  for (const Scene& scene : scenes) {
    const CameraIntrinsics camera = camera_for(scene.size.width, scene.size.height);
    const DenseMomentEngine engine(camera);
    const cv::Mat1b gray =
        antialiased_quadrilateral(scene.size, scene.corners, scene.background, scene.object, 2.0, seed++);
    const ObjectPolarity polarity = scene.object > scene.background ? ObjectPolarity::bright : ObjectPolarity::dark;
    const GradedBinarization found = graded_binarization(gray, polarity);
    REQUIRE(found.high - found.low > 100);  // the wide band of a real frame
    if (scene.crosses_right_edge) {
      // The last column holds full-weight runs and band pixels.
      const cv::Mat1b last = gray.col(gray.cols - 1);
      REQUIRE(cv::countNonZero(last >= found.high) > 50);
      REQUIRE(cv::countNonZero((last > found.low) & (last < found.high)) > 0);
    }
    const int middle = (found.low + found.high) / 2;
    for (const GradedBinarization& g :
         {found, GradedBinarization{middle, middle + 3, polarity}, GradedBinarization{0, 255, polarity}}) {
      const double difference = worst_relative_difference(engine.compute_graded(gray, g), layer_cake(engine, gray, g));
      INFO(scene.name << " levels " << g.low << ".." << g.high << ": worst relative difference " << difference);
      CHECK(difference <= 1e-9);
    }
  }
}

TEST_CASE("graded_moments_of_a_noise_image_equal_the_layer_cake_mean") {
  const CameraIntrinsics camera = camera_for(97, 61);  // runs of a few pixels, band pixels everywhere
  cv::Mat1b gray(camera.height, camera.width);
  cv::randu(gray, 0, 256);
  const DenseMomentEngine engine(camera);
  for (const ObjectPolarity polarity : {ObjectPolarity::bright, ObjectPolarity::dark}) {
    for (const auto& levels : {std::pair{40, 200}, std::pair{100, 102}, std::pair{0, 255}}) {
      const GradedBinarization g{levels.first, levels.second, polarity};
      INFO("levels " << g.low << ".." << g.high << " dark " << (polarity == ObjectPolarity::dark));
      CHECK(worst_relative_difference(engine.compute_graded(gray, g), layer_cake(engine, gray, g)) <= 1e-9);
    }
  }
}

TEST_CASE("a_one_level_band_gives_the_binary_moments_bit_for_bit") {
  const CameraIntrinsics camera = camera_for(130, 67);
  cv::Mat1b gray(camera.height, camera.width);
  cv::randu(gray, 0, 256);
  const DenseMomentEngine engine(camera);
  for (const ObjectPolarity polarity : {ObjectPolarity::bright, ObjectPolarity::dark}) {
    for (const int t : {0, 1, 127, 254}) {
      INFO("threshold " << t << " dark " << (polarity == ObjectPolarity::dark));
      CHECK(engine.compute_graded(gray, GradedBinarization{t, t + 1, polarity}).m ==
            engine.compute(gray, Binarization{t, polarity}).m);
    }
  }
}

TEST_CASE("graded_moments_reject_an_empty_or_inverted_band") {
  const CameraIntrinsics camera = camera_for(16, 8);
  const DenseMomentEngine engine(camera);
  const cv::Mat1b gray(camera.height, camera.width, uchar{0});
  CHECK_THROWS_AS(graded_dense_moments(engine, gray, GradedBinarization{50, 50}), std::invalid_argument);
  CHECK_THROWS_AS(graded_dense_moments(engine, gray, GradedBinarization{60, 50}), std::invalid_argument);
  CHECK_THROWS_AS(graded_dense_moments(engine, gray, GradedBinarization{-1, 50}), std::invalid_argument);
  CHECK_THROWS_AS(graded_dense_moments(engine, gray, GradedBinarization{0, 256}), std::invalid_argument);
  CHECK_NOTHROW(graded_dense_moments(engine, gray, GradedBinarization{0, 255}));
}

TEST_CASE("graded_levels_sit_inside_the_noisy_background_and_object_levels") {
  cv::Mat1b gray(240, 320, uchar{40});
  cv::rectangle(gray, cv::Rect(100, 60, 120, 100), cv::Scalar(200), cv::FILLED);
  cv::Mat1s noise(gray.size());
  cv::RNG rng(7);
  rng.fill(noise, cv::RNG::NORMAL, 0.0, 3.0);
  cv::Mat1b noisy;
  cv::add(gray, noise, noisy, cv::noArray(), CV_8U);
  const GradedBinarization g = graded_binarization(noisy, ObjectPolarity::bright);
  // σ = 3 grey levels: low ≈ 40 + 5·3 = 55, high ≈ 200 − 15 = 185; the MAD of integer levels
  // estimates σ to within a level, which moves each bound by up to 5 levels.
  CHECK(g.low >= 50);
  CHECK(g.low <= 60);
  CHECK(g.high >= 180);
  CHECK(g.high <= 190);
  // No background pixel reaches `low`: the noise does not leak into the weights.
  int leaked = 0;
  for (int v = 0; v < noisy.rows; ++v) {
    for (int u = 0; u < noisy.cols; ++u) {
      if (gray(v, u) == 40 && noisy(v, u) > g.low) ++leaked;
    }
  }
  CHECK(leaked == 0);
}

TEST_CASE("graded_binarization_falls_back_to_otsu_when_the_levels_are_too_close") {
  cv::Mat1b gray(64, 64, uchar{100});
  cv::rectangle(gray, cv::Rect(20, 20, 20, 20), cv::Scalar(104), cv::FILLED);
  const GradedBinarization g = graded_binarization(gray, ObjectPolarity::bright);
  CHECK(g.high == g.low + 1);
  CHECK(g.low == otsu_threshold(gray));
}

TEST_CASE("graded_moments_of_an_antialiased_polygon_beat_binary_moments") {
  // A tilted quadrilateral drawn with exact area coverage by supersampling 16 × 16 per pixel:
  // each pixel's grey level is bg + coverage · (fg − bg), as a camera integrates light.
  const CameraIntrinsics camera = camera_for(320, 240);
  const std::vector<cv::Point2d> corners = {{71.3, 52.8}, {243.9, 70.2}, {221.4, 190.6}, {88.7, 171.1}};
  constexpr int kSub = 16;
  cv::Mat1b big(camera.height * kSub, camera.width * kSub, uchar{0});
  // Pixel (u, v) of the fine grid has its centre at ((u + ½)/kSub − ½, …) of the coarse one.
  std::vector<cv::Point2d> scaled;
  for (const auto& p : corners) scaled.emplace_back((p.x + 0.5) * kSub - 0.5, (p.y + 0.5) * kSub - 0.5);
  sim::rasterize_polygon(big, scaled, 255);
  cv::Mat coverage;
  cv::resize(big, coverage, cv::Size(camera.width, camera.height), 0, 0, cv::INTER_AREA);
  cv::Mat1b gray;
  coverage.convertTo(gray, CV_8U, 180.0 / 255.0, 30.0);  // background 30, object 210

  std::vector<double> x, y;
  for (const auto& p : corners) {
    x.push_back(camera.normalised_x(p.x));
    y.push_back(camera.normalised_y(p.y));
  }
  const MomentSet<double> exact = polygon_moments(x.data(), y.data(), x.size());
  const DenseMomentEngine engine(camera);
  const MomentSet<double> graded = graded_dense_moments(engine, gray, graded_binarization(gray, ObjectPolarity::bright));
  const MomentSet<double> binary = engine.compute(gray, Binarization{otsu_threshold(gray), ObjectPolarity::bright});
  double worst_graded = 0.0, worst_binary = 0.0;
  double radius = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) radius = std::max({radius, std::abs(x[k]), std::abs(y[k])});
  for_each_moment(kMaxMomentOrder, [&](int i, int j, int) {
    worst_graded = std::max(worst_graded, scaled_difference(graded, exact, i, j, radius));
    worst_binary = std::max(worst_binary, scaled_difference(binary, exact, i, j, radius));
  });
  INFO("worst scaled error, orders <= 6: graded " << worst_graded << ", binary " << worst_binary);
  // The 8-bit rounding of the coverage (±1/360 of a pixel per boundary pixel) and the 1/256
  // supersampling grid bound the graded error; binary moments carry the staircase.
  CHECK(worst_graded < 1e-4);  // measured 2.7e-5
  CHECK(worst_graded * 5.0 < worst_binary);
}

}  // namespace vservo
