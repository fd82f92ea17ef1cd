// Dense moments of binarised images: SIMD mask scans against the scalar scan, the transition
// algorithm against per-pixel square integrals, low orders against cv::moments, and rasterised
// polygons against their exact moments.
#include "vservo/host/dense_moments.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <new>
#include <stdexcept>
#include <vector>

#include <catch2/catch.hpp>
#include <opencv2/imgproc.hpp>

#include "vservo/common/polygon_moments.hpp"

// This executable replaces the global allocation functions to count heap allocations inside a
// window, so that "compute() does not allocate" is checked rather than promised.
#include "allocation_counter.hpp"

using vservo::test::g_allocations;
using vservo::test::g_count_allocations;

namespace vservo {
namespace {

constexpr std::size_t idx(int i, int j) { return static_cast<std::size_t>(moment_index(i, j)); }

// Principal point off the image centre and px != py, so that mixing up x and y or u0 and v0 shows.
CameraIntrinsics camera_for(int width, int height) {
  CameraIntrinsics camera;
  camera.px = 610.0;
  camera.py = 590.0;
  camera.u0 = 0.5 * width + 7.25;
  camera.v0 = 0.5 * height - 3.5;
  camera.width = width;
  camera.height = height;
  return camera;
}

// Uniform noise (runs of about two pixels: many transitions) or smooth blobs (long runs).
cv::Mat random_image(int width, int height, std::uint64_t seed, bool blobs) {
  cv::RNG rng(seed);
  if (!blobs) {
    cv::Mat noise(height, width, CV_8UC1);
    rng.fill(noise, cv::RNG::UNIFORM, 0, 256);
    return noise;
  }
  cv::Mat coarse(height / 16 + 2, width / 16 + 2, CV_8UC1);
  rng.fill(coarse, cv::RNG::UNIFORM, 0, 256);
  cv::Mat smooth;
  cv::resize(coarse, smooth, cv::Size(width, height), 0.0, 0.0, cv::INTER_CUBIC);
  return smooth;
}

// The same pixels seen through a view whose rows do not start at aligned or consecutive
// addresses.
cv::Mat strided_copy(const cv::Mat& image, cv::Mat& storage) {
  storage = cv::Mat(image.rows + 4, image.cols + 37, CV_8UC1, cv::Scalar(0x5a));
  cv::Mat view = storage(cv::Rect(13, 3, image.cols, image.rows));
  image.copyTo(view);
  return view;
}

bool is_foreground(std::uint8_t value, const Binarization& b) {
  const bool bright = value > b.threshold;
  return b.polarity == ObjectPolarity::bright ? bright : !bright;
}

// ∫ t^n over [lo, hi], straight from the antiderivative.
double power_integral(double lo, double hi, int n) {
  return (std::pow(hi, n + 1) - std::pow(lo, n + 1)) / (n + 1);
}

struct Reference {
  MomentSet<double> moments;
  MomentArray<double> magnitude;  // ∫ |x^i y^j| over the region: the scale of rounding errors
};

// Textbook definition: sum over foreground pixels of the exact integral over the pixel square.
// The per-pixel factors are cached per column and row; the sum is in long double.
Reference textbook_moments(const cv::Mat& gray, const CameraIntrinsics& camera,
                           const Binarization& b) {
  constexpr int kPowers = kMaxMomentOrder + 1;
  std::vector<std::array<double, kPowers>> ix(static_cast<std::size_t>(gray.cols));
  std::vector<std::array<double, kPowers>> iy(static_cast<std::size_t>(gray.rows));
  for (int u = 0; u < gray.cols; ++u) {
    for (int i = 0; i < kPowers; ++i) {
      ix[static_cast<std::size_t>(u)][static_cast<std::size_t>(i)] =
          power_integral(camera.normalised_x(u - 0.5), camera.normalised_x(u + 0.5), i);
    }
  }
  for (int v = 0; v < gray.rows; ++v) {
    for (int j = 0; j < kPowers; ++j) {
      iy[static_cast<std::size_t>(v)][static_cast<std::size_t>(j)] =
          power_integral(camera.normalised_y(v - 0.5), camera.normalised_y(v + 0.5), j);
    }
  }
  std::array<long double, kMomentCount> sum{}, magnitude{};
  for (int v = 0; v < gray.rows; ++v) {
    const std::uint8_t* row = gray.ptr<std::uint8_t>(v);
    const auto& y = iy[static_cast<std::size_t>(v)];
    for (int u = 0; u < gray.cols; ++u) {
      if (!is_foreground(row[u], b)) continue;
      const auto& x = ix[static_cast<std::size_t>(u)];
      for_each_moment(kMaxMomentOrder, [&](int i, int j, int index) {
        const long double term = static_cast<long double>(x[static_cast<std::size_t>(i)]) *
                                 static_cast<long double>(y[static_cast<std::size_t>(j)]);
        sum[static_cast<std::size_t>(index)] += term;
        magnitude[static_cast<std::size_t>(index)] += std::fabs(term);
      });
    }
  }
  Reference reference;
  for (std::size_t k = 0; k < sum.size(); ++k) {
    reference.moments.m[k] = static_cast<double>(sum[k]);
    reference.magnitude[k] = static_cast<double>(magnitude[k]);
  }
  return reference;
}

// |got − want| <= relative · ∫|x^i y^j|, which is a plain relative error for the moments that are
// sums of positive terms and stays meaningful for those that nearly cancel (m10 of a centred blob).
void check_moments_close(const MomentSet<double>& got, const MomentSet<double>& want,
                         const MomentArray<double>& magnitude, double relative) {
  for_each_moment(kMaxMomentOrder, [&](int i, int j, int index) {
    const std::size_t k = static_cast<std::size_t>(index);
    INFO("m" << i << j << " got " << got.m[k] << " want " << want.m[k]);
    CHECK(std::fabs(got.m[k] - want.m[k]) <= relative * magnitude[k]);
  });
}

std::vector<MaskScan> simd_scans() {
  std::vector<MaskScan> scans;
  for (MaskScan scan : {MaskScan::sse2, MaskScan::avx2}) {
    if (DenseMomentEngine::available(scan)) {
      scans.push_back(scan);
    } else {
      WARN("mask scan " << static_cast<int>(scan) << " not available here: not tested");
    }
  }
  return scans;
}

// Full image [−½, W − ½] × [−½, H − ½], in closed form.
MomentSet<double> rectangle_moments(const CameraIntrinsics& c) {
  MomentSet<double> moments;
  for_each_moment(kMaxMomentOrder, [&](int i, int j, int index) {
    moments.m[static_cast<std::size_t>(index)] =
        power_integral(c.normalised_x(-0.5), c.normalised_x(c.width - 0.5), i) *
        power_integral(c.normalised_y(-0.5), c.normalised_y(c.height - 0.5), j);
  });
  return moments;
}

MomentArray<double> abs_values(const MomentSet<double>& moments) {
  MomentArray<double> a{};
  for (std::size_t k = 0; k < a.size(); ++k) a[k] = std::fabs(moments.m[k]);
  return a;
}

}  // namespace

TEST_CASE("simd_mask_scans_match_scalar_scan_bit_for_bit", "[dense_moments]") {
  const std::vector<MaskScan> scans = simd_scans();
  const std::vector<cv::Size> sizes = {{1, 1},   {7, 3},    {63, 5},   {64, 4},  {65, 9},
                                       {127, 17}, {128, 2}, {129, 31}, {641, 479},
                                       {4096, 2}, {4097, 3}, {4300, 2}};
  std::uint64_t seed = 1;
  for (const cv::Size& size : sizes) {
    const DenseMomentEngine engine(camera_for(size.width, size.height));
    for (bool blobs : {false, true}) {
      cv::Mat storage;
      const cv::Mat image = strided_copy(random_image(size.width, size.height, seed++, blobs),
                                         storage);
      for (int threshold : {0, 100, 127, 254}) {
        for (ObjectPolarity polarity : {ObjectPolarity::bright, ObjectPolarity::dark}) {
          const Binarization b{threshold, polarity};
          const MomentSet<double> scalar = engine.compute(image, b, MaskScan::scalar);
          INFO(size.width << "x" << size.height << " blobs " << blobs << " threshold "
                          << threshold << " dark " << (polarity == ObjectPolarity::dark));
          for (MaskScan scan : scans) {
            INFO("scan " << static_cast<int>(scan));
            CHECK(engine.compute(image, b, scan).m == scalar.m);
          }
          CHECK(engine.compute(image.clone(), b).m == engine.compute(image, b).m);
        }
      }
    }
  }
}

TEST_CASE("graded_simd_mask_scans_match_scalar_scan_bit_for_bit", "[dense_moments]") {
  const std::vector<MaskScan> scans = simd_scans();
  const std::vector<cv::Size> sizes = {{1, 1}, {63, 5}, {65, 9}, {129, 31}, {641, 479}, {4097, 3}};
  std::uint64_t seed = 50;
  for (const cv::Size& size : sizes) {
    const DenseMomentEngine engine(camera_for(size.width, size.height));
    for (bool blobs : {false, true}) {
      cv::Mat storage;
      const cv::Mat image = strided_copy(random_image(size.width, size.height, seed++, blobs), storage);
      for (const auto& band : {std::pair{0, 255}, std::pair{40, 200}, std::pair{254, 255}}) {
        for (ObjectPolarity polarity : {ObjectPolarity::bright, ObjectPolarity::dark}) {
          const GradedBinarization g{band.first, band.second, polarity};
          const MomentSet<double> scalar = engine.compute_graded(image, g, MaskScan::scalar);
          INFO(size.width << "x" << size.height << " blobs " << blobs << " band " << g.low << ".." << g.high << " dark "
                          << (polarity == ObjectPolarity::dark));
          for (MaskScan scan : scans) {
            INFO("scan " << static_cast<int>(scan));
            CHECK(engine.compute_graded(image, g, scan).m == scalar.m);
          }
        }
      }
    }
  }
}

TEST_CASE("dense_moments_match_textbook_pixel_sums", "[dense_moments]") {
  const std::vector<cv::Size> sizes = {{1, 1}, {63, 5}, {64, 64}, {65, 33}, {641, 479}, {4099, 3}};
  std::uint64_t seed = 100;
  for (const cv::Size& size : sizes) {
    const CameraIntrinsics camera = camera_for(size.width, size.height);
    const DenseMomentEngine engine(camera);
    for (bool blobs : {false, true}) {
      cv::Mat storage;
      const cv::Mat image = strided_copy(random_image(size.width, size.height, seed++, blobs),
                                         storage);
      for (const Binarization& b : {Binarization{127, ObjectPolarity::bright},
                                    Binarization{90, ObjectPolarity::dark}}) {
        INFO(size.width << "x" << size.height << " blobs " << blobs << " threshold "
                        << b.threshold);
        const Reference reference = textbook_moments(image, camera, b);
        const MomentSet<double> moments = engine.compute(image, b);
        CHECK(moments.kind == MomentKind::dense);
        check_moments_close(moments, reference.moments, reference.magnitude, 1e-10);
      }
    }
  }
}

// cv::moments(mask, true) gives point sums M_pq = Σ u^p v^q over foreground pixel centres. Over a
// pixel square, ∫ (u' − u0)^n du' = c^n for n <= 1, c² + 1/12 for n = 2 and c³ + c/4 for n = 3
// (c = u − u0), and du' = px dx, so with N = M00, Σc = M10 − u0 N, Σc² = M20 − 2 u0 M10 + u0² N:
//   m00 = N / (px py)                        m10 = Σc / (px² py)
//   m11 = Σ(u − u0)(v − v0) / (px² py²)      m20 = (Σc² + N/12) / (px³ py)
//   m30 = (Σc³ + Σc/4) / (px⁴ py)            and symmetrically for m01, m02.
TEST_CASE("low_order_moments_equal_opencv_point_sums", "[dense_moments]") {
  std::uint64_t seed = 200;
  for (const cv::Size& size : std::vector<cv::Size>{{640, 480}, {333, 217}}) {
    const CameraIntrinsics c = camera_for(size.width, size.height);
    const DenseMomentEngine engine(c);
    for (bool blobs : {false, true}) {
      const cv::Mat image = random_image(size.width, size.height, seed++, blobs);
      const Binarization b{140, ObjectPolarity::bright};
      cv::Mat mask;
      cv::threshold(image, mask, b.threshold, 255, cv::THRESH_BINARY);
      const cv::Moments cv_m = cv::moments(mask, true);
      const MomentSet<double> m = engine.compute(image, b);
      const Reference reference = textbook_moments(image, c, b);

      const double n = cv_m.m00;
      const double su = cv_m.m10 - c.u0 * n;
      const double sv = cv_m.m01 - c.v0 * n;
      const double suu = cv_m.m20 - 2.0 * c.u0 * cv_m.m10 + c.u0 * c.u0 * n;
      const double svv = cv_m.m02 - 2.0 * c.v0 * cv_m.m01 + c.v0 * c.v0 * n;
      const double suv = cv_m.m11 - c.u0 * cv_m.m01 - c.v0 * cv_m.m10 + c.u0 * c.v0 * n;
      const double suuu = cv_m.m30 - 3.0 * c.u0 * cv_m.m20 + 3.0 * c.u0 * c.u0 * cv_m.m10 -
                          c.u0 * c.u0 * c.u0 * n;
      const double svvv = cv_m.m03 - 3.0 * c.v0 * cv_m.m02 + 3.0 * c.v0 * c.v0 * cv_m.m01 -
                          c.v0 * c.v0 * c.v0 * n;
      MomentSet<double> expected = m;  // entries not derived below compare equal to themselves
      expected.at(0, 0) = n / (c.px * c.py);
      expected.at(1, 0) = su / (c.px * c.px * c.py);
      expected.at(0, 1) = sv / (c.px * c.py * c.py);
      expected.at(1, 1) = suv / (c.px * c.px * c.py * c.py);
      expected.at(2, 0) = (suu + n / 12.0) / (c.px * c.px * c.px * c.py);
      expected.at(0, 2) = (svv + n / 12.0) / (c.px * c.py * c.py * c.py);
      expected.at(3, 0) = (suuu + su / 4.0) / (std::pow(c.px, 4) * c.py);
      expected.at(0, 3) = (svvv + sv / 4.0) / (c.px * std::pow(c.py, 4));
      INFO(size.width << "x" << size.height << " blobs " << blobs);
      CHECK(m(0, 0) == Approx(expected(0, 0)).epsilon(1e-14));
      check_moments_close(m, expected, reference.magnitude, 1e-12);
      // and the 1/12 is really there: without it m20 would be off by far more than rounding
      CHECK(std::fabs(m(2, 0) - suu / (c.px * c.px * c.px * c.py)) >
            1e-6 * reference.magnitude[idx(2, 0)]);
    }
  }
}

TEST_CASE("dark_polarity_gives_the_complement", "[dense_moments]") {
  const CameraIntrinsics camera = camera_for(333, 217);
  const DenseMomentEngine engine(camera);
  const MomentSet<double> full = rectangle_moments(camera);
  const cv::Mat image = random_image(camera.width, camera.height, 300, true);
  for (int threshold : {0, 60, 127, 200, 254}) {
    INFO("threshold " << threshold);
    const MomentSet<double> bright = engine.compute(image, {threshold, ObjectPolarity::bright});
    const MomentSet<double> dark = engine.compute(image, {threshold, ObjectPolarity::dark});
    MomentSet<double> sum;
    for (std::size_t k = 0; k < sum.m.size(); ++k) sum.m[k] = bright.m[k] + dark.m[k];
    MomentArray<double> scale{};
    for (std::size_t k = 0; k < scale.size(); ++k) {
      scale[k] = std::fabs(bright.m[k]) + std::fabs(dark.m[k]) + std::fabs(full.m[k]);
    }
    check_moments_close(sum, full, scale, 1e-12);
    // value <= t  ⟺  255 − value > 254 − t: the same mask, so the same bits
    const cv::Mat inverted = 255 - image;
    CHECK(engine.compute(inverted, {254 - threshold, ObjectPolarity::bright}).m == dark.m);
  }
}

TEST_CASE("full_foreground_rows_reach_the_image_edges", "[dense_moments]") {
  // widths below, at and beyond a 64-column mask word, so the run ends both inside the tail
  // word and at the carry out of the last full word
  for (int width : {1, 63, 64, 100, 128, 130, 4096}) {
    const CameraIntrinsics camera = camera_for(width, 9);
    const DenseMomentEngine engine(camera);
    INFO("width " << width);
    const cv::Mat white(camera.height, width, CV_8UC1, cv::Scalar(255));
    const MomentSet<double> full = rectangle_moments(camera);
    for (MaskScan scan : {MaskScan::scalar, DenseMomentEngine::fastest_available()}) {
      check_moments_close(engine.compute(white, {127, ObjectPolarity::bright}, scan), full,
                          abs_values(full), 1e-12);
    }
    cv::Mat striped = random_image(width, camera.height, 400, false);
    striped.row(0).setTo(255);
    striped.row(4).setTo(255);
    striped.row(8).setTo(255);
    const Binarization b{127, ObjectPolarity::bright};
    const Reference reference = textbook_moments(striped, camera, b);
    check_moments_close(engine.compute(striped, b), reference.moments, reference.magnitude, 1e-10);
  }
}

TEST_CASE("empty_image_has_zero_moments", "[dense_moments]") {
  const CameraIntrinsics camera = camera_for(130, 70);
  const DenseMomentEngine engine(camera);
  const cv::Mat black = cv::Mat::zeros(camera.height, camera.width, CV_8UC1);
  const cv::Mat white(camera.height, camera.width, CV_8UC1, cv::Scalar(255));
  const MomentArray<double> zero{};
  for (MaskScan scan : {MaskScan::scalar, DenseMomentEngine::fastest_available()}) {
    CHECK(engine.compute(black, {127, ObjectPolarity::bright}, scan).m == zero);
    CHECK(engine.compute(white, {127, ObjectPolarity::dark}, scan).m == zero);
    CHECK(engine.compute(white, {255, ObjectPolarity::bright}, scan).m == zero);
    CHECK(engine.compute(black, {-1, ObjectPolarity::dark}, scan).m == zero);
  }
}

TEST_CASE("threshold_value_itself_is_background_for_bright_objects", "[dense_moments]") {
  const CameraIntrinsics camera = camera_for(70, 20);
  const DenseMomentEngine engine(camera);
  const MomentSet<double> full = rectangle_moments(camera);
  const MomentArray<double> zero{};
  const auto uniform = [&](int value) {
    return cv::Mat(camera.height, camera.width, CV_8UC1, cv::Scalar(value));
  };
  const auto check_full = [&](const MomentSet<double>& m) {
    check_moments_close(m, full, abs_values(full), 1e-12);
  };
  for (int t : {0, 1, 127, 254, 255}) {
    INFO("threshold " << t);
    CHECK(engine.compute(uniform(t), {t, ObjectPolarity::bright}).m == zero);
    check_full(engine.compute(uniform(t), {t, ObjectPolarity::dark}));
    if (t < 255) {
      check_full(engine.compute(uniform(t + 1), {t, ObjectPolarity::bright}));
      CHECK(engine.compute(uniform(t + 1), {t, ObjectPolarity::dark}).m == zero);
    }
  }
  // thresholds outside 0…255 leave one class empty
  check_full(engine.compute(uniform(0), {-1, ObjectPolarity::bright}));
  CHECK(engine.compute(uniform(255), {255, ObjectPolarity::bright}).m == zero);
  CHECK(engine.compute(uniform(255), {1000, ObjectPolarity::bright}).m == zero);
  check_full(engine.compute(uniform(255), {1000, ObjectPolarity::dark}));
  CHECK(engine.compute(uniform(0), {-5, ObjectPolarity::dark}).m == zero);
}

TEST_CASE("otsu_threshold_equals_opencv_choice", "[dense_moments]") {
  std::vector<cv::Mat> images;
  images.push_back(random_image(640, 480, 500, false));
  images.push_back(random_image(641, 479, 501, true));
  cv::Mat bimodal(300, 200, CV_8UC1);
  cv::RNG rng(502);
  rng.fill(bimodal.rowRange(0, 120), cv::RNG::NORMAL, 60, 15);
  rng.fill(bimodal.rowRange(120, 300), cv::RNG::NORMAL, 170, 25);
  images.push_back(bimodal);
  cv::Mat two_levels(50, 50, CV_8UC1, cv::Scalar(30));
  two_levels(cv::Rect(10, 10, 20, 20)).setTo(200);
  images.push_back(two_levels);
  cv::Mat gradient(1, 256, CV_8UC1);
  for (int u = 0; u < 256; ++u) gradient.at<std::uint8_t>(0, u) = static_cast<std::uint8_t>(u);
  images.push_back(gradient);
  images.push_back(cv::Mat(40, 30, CV_8UC1, cv::Scalar(77)));  // constant
  cv::Mat storage;
  images.push_back(strided_copy(bimodal, storage));  // non-continuous view
  for (std::size_t k = 0; k < images.size(); ++k) {
    cv::Mat binary;
    const double expected =
        cv::threshold(images[k], binary, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU);
    INFO("image " << k);
    CHECK(otsu_threshold(images[k]) == static_cast<int>(expected));
  }
  CHECK_THROWS_AS(otsu_threshold(cv::Mat()), std::invalid_argument);
  CHECK_THROWS_AS(otsu_threshold(cv::Mat(4, 4, CV_16UC1)), std::invalid_argument);
}

TEST_CASE("compute_and_compute_graded_do_not_allocate", "[dense_moments]") {
  const CameraIntrinsics camera = camera_for(4200, 5);  // more than one 4096-column chunk
  const DenseMomentEngine engine(camera);
  cv::Mat storage;
  const cv::Mat image = strided_copy(random_image(camera.width, camera.height, 600, false), storage);
  std::vector<MaskScan> scans = simd_scans();
  scans.push_back(MaskScan::scalar);
  double checksum = 0.0;
  g_allocations = 0;
  g_count_allocations = true;
  for (MaskScan scan : scans) {
    for (int threshold : {-1, 127, 255}) {
      checksum += engine.compute(image, {threshold, ObjectPolarity::bright}, scan).m[0];
      checksum += engine.compute(image, {threshold, ObjectPolarity::dark}, scan).m[0];
    }
  }
  checksum += engine.compute(image, Binarization{}).m[0];
  checksum += engine.compute_graded(image, GradedBinarization{40, 200}).m[0];
  checksum += engine.compute_graded(image, GradedBinarization{40, 200, ObjectPolarity::dark}).m[0];
  g_count_allocations = false;
  CHECK(g_allocations == 0);
  CHECK(checksum > 0.0);
}

TEST_CASE("wrong_image_type_or_size_throws", "[dense_moments]") {
  const CameraIntrinsics camera = camera_for(64, 48);
  const DenseMomentEngine engine(camera);
  const Binarization b;
  CHECK_THROWS_AS(engine.compute(cv::Mat(), b), std::invalid_argument);
  CHECK_THROWS_AS(engine.compute(cv::Mat(48, 64, CV_8UC3), b), std::invalid_argument);
  CHECK_THROWS_AS(engine.compute(cv::Mat(48, 64, CV_16UC1), b), std::invalid_argument);
  CHECK_THROWS_AS(engine.compute(cv::Mat(48, 64, CV_32FC1), b), std::invalid_argument);
  CHECK_THROWS_AS(engine.compute(cv::Mat(48, 65, CV_8UC1), b), std::invalid_argument);
  CHECK_THROWS_AS(engine.compute(cv::Mat(64, 48, CV_8UC1), b), std::invalid_argument);
  CHECK_NOTHROW(engine.compute(cv::Mat(48, 64, CV_8UC1, cv::Scalar(0)), b));
  CHECK_THROWS_AS(engine.compute_graded(cv::Mat(48, 65, CV_8UC1), GradedBinarization{}), std::invalid_argument);
  CHECK_THROWS_AS(engine.compute_graded(cv::Mat(48, 64, CV_16UC1), GradedBinarization{}), std::invalid_argument);

  CameraIntrinsics no_size = camera;
  no_size.width = 0;
  CHECK_THROWS_AS(DenseMomentEngine(no_size), std::invalid_argument);
  CameraIntrinsics no_focal = camera;
  no_focal.py = 0.0;
  CHECK_THROWS_AS(DenseMomentEngine(no_focal), std::invalid_argument);
}

namespace {

// Pixel-centre sampling: pixel (u, v) is foreground iff (u, v) lies inside the polygon (even-odd
// rule, half-open in v so that a vertex row is counted once).
cv::Mat rasterise_by_centres(const std::vector<cv::Point2d>& polygon, int width, int height) {
  cv::Mat image = cv::Mat::zeros(height, width, CV_8UC1);
  std::vector<double> crossings;
  for (int v = 0; v < height; ++v) {
    crossings.clear();
    for (std::size_t k = 0; k < polygon.size(); ++k) {
      const cv::Point2d& a = polygon[k];
      const cv::Point2d& b = polygon[(k + 1) % polygon.size()];
      if ((a.y <= v) != (b.y <= v)) crossings.push_back(a.x + (v - a.y) * (b.x - a.x) / (b.y - a.y));
    }
    std::sort(crossings.begin(), crossings.end());
    for (std::size_t k = 0; k + 1 < crossings.size(); k += 2) {
      const int first = std::max(0, static_cast<int>(std::ceil(crossings[k])));
      const int last = std::min(width - 1, static_cast<int>(std::ceil(crossings[k + 1])) - 1);
      for (int u = first; u <= last; ++u) image.at<std::uint8_t>(v, u) = 255;
    }
  }
  return image;
}

constexpr double kPi = 3.14159265358979323846;

std::vector<cv::Point2d> star(cv::Point2d centre, double outer, double inner, int spikes,
                              double phase) {
  std::vector<cv::Point2d> polygon;
  for (int k = 0; k < 2 * spikes; ++k) {
    const double angle = phase + kPi * k / spikes;
    const double r = (k % 2 == 0) ? outer : inner;
    polygon.emplace_back(centre.x + r * std::cos(angle), centre.y + r * std::sin(angle));
  }
  return polygon;
}

}  // namespace

// Rasterised and exact region differ only inside pixel squares that the outline crosses. A
// segment spanning Δu × Δv pixels crosses at most |Δu| + |Δv| + 3 squares, and each square
// changes m_ij by at most ∫|x^i y^j| over it <= Xmax^i Ymax^j / (px py). Hence
//   |Δm_ij| <= B · Xmax^i Ymax^j / (px py),   B = Σ_edges (|Δu| + |Δv| + 3),
// i.e. a relative error of order perimeter / area in pixels (here 4 % to 22 %; the observed error is
// far smaller because the per-row errors along an edge have both signs).
TEST_CASE("rasterised_polygon_moments_approach_exact_polygon_moments", "[dense_moments]") {
  const CameraIntrinsics c = camera_for(640, 480);
  const DenseMomentEngine engine(c);
  const std::vector<std::vector<cv::Point2d>> polygons = {
      star({331.3, 236.7}, 230.0, 120.0, 7, 0.1),  // non-convex, about 30 % of the image
      star({300.2, 250.9}, 200.0, 60.0, 23, 0.7),
      {{20.5, 30.25}, {600.75, 60.5}, {450.1, 400.9}, {300.3, 150.2}, {90.6, 440.4}},
  };
  for (std::size_t p = 0; p < polygons.size(); ++p) {
    const std::vector<cv::Point2d>& polygon = polygons[p];
    std::vector<double> x, y;
    double boundary_pixels = 0.0, x_max = 0.0, y_max = 0.0;
    for (std::size_t k = 0; k < polygon.size(); ++k) {
      const cv::Point2d& a = polygon[k];
      const cv::Point2d& b = polygon[(k + 1) % polygon.size()];
      x.push_back(c.normalised_x(a.x));
      y.push_back(c.normalised_y(a.y));
      boundary_pixels += std::fabs(b.x - a.x) + std::fabs(b.y - a.y) + 3.0;
      x_max = std::max(x_max, std::fabs(c.normalised_x(a.x)) + 1.0 / c.px);
      y_max = std::max(y_max, std::fabs(c.normalised_y(a.y)) + 1.0 / c.py);
    }
    const MomentSet<double> exact = polygon_moments(x.data(), y.data(), x.size());
    const cv::Mat image = rasterise_by_centres(polygon, c.width, c.height);
    const MomentSet<double> m = engine.compute(image, {127, ObjectPolarity::bright});
    INFO("polygon " << p << ", bound " << boundary_pixels << " boundary pixels for an area of "
                    << exact(0, 0) * c.px * c.py << " pixels");
    for_each_moment(kMaxMomentOrder, [&](int i, int j, int index) {
      const std::size_t k = static_cast<std::size_t>(index);
      const double bound = boundary_pixels * std::pow(x_max, i) * std::pow(y_max, j) / (c.px * c.py);
      INFO("m" << i << j << " raster " << m.m[k] << " exact " << exact.m[k]);
      CHECK(std::fabs(m.m[k] - exact.m[k]) <= bound);
    });
    CHECK(boundary_pixels / (exact(0, 0) * c.px * c.py) < 0.25);  // the bound is a useful one
    CHECK(m(0, 0) == Approx(exact(0, 0)).epsilon(1e-3));           // and the truth much closer
  }
}

}  // namespace vservo
