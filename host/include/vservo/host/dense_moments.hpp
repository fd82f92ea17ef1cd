// Dense moments (order <= 6, normalised coordinates) of the binarised object in a grayscale image.
//
// The region is the union of the foreground pixel squares [u − ½, u + ½] × [v − ½, v + ½], and
// m_ij is the exact integral of x^i y^j over it, each square having area 1/(px·py). Because
// ∫ x^i y^j over a square is separable, a row v contributes
//
//   m_ij += S_i(v) · Y_j(v),   S_i(v) = Σ_runs [X_i(b + ½) − X_i(a − ½)],   X_i(u) = x(u)^(i+1)/(i+1),
//                              Y_j(v) = (y(v + ½)^(j+1) − y(v − ½)^(j+1)) / (j + 1),
//
// for its foreground runs of columns [a, b]. Run ends are the transitions of the row's foreground
// mask, found 64 columns at a time with SIMD compares, so the cost is one pass over the bytes plus
// one table row per transition. Compared with cv::moments' point sums Σ u^i v^j, the values agree
// exactly for m00, m10, m01, m11 and differ by the pixel's own second moment (1/12 per pixel in
// m20, m02) and its like for the higher even powers.
//
// Graded moments weight each pixel square by w(I) of its grey level (graded_moments.hpp says why).
// The weights are the layer-cake mean of the binary classes over the thresholds t = low … high − 1:
//
//   bright, [I > t]:  w = (1/span) Σ_t [I > t]  = clamp(I − low, 0, span) / span,
//   dark,  [I <= t]:  w = (1/span) Σ_t [I <= t] = clamp(high − I, 0, span) / span,   span = high − low,
//
// so w is 0 or 1 outside the band low < I < high and fractional inside it. The full-weight pixels
// (I >= high, resp. I <= low) form runs as a binary class does; each band pixel u adds
// w · [X_i(u + ½) − X_i(u − ½)] to its row's S_i. One pass gives the mean of the span binary ones.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "vservo/common/moment_set.hpp"
#include "vservo/host/camera_intrinsics.hpp"

namespace vservo {

// bright: foreground is value > threshold; dark: foreground is value <= threshold. The two are
// complements for the same threshold, as with THRESH_BINARY and THRESH_BINARY_INV.
enum class ObjectPolarity : std::uint8_t { bright, dark };

struct Binarization {
  int threshold = 127;  // any int; below 0 or from 255 up, one class is empty
  ObjectPolarity polarity = ObjectPolarity::bright;
};

// Levels of graded moments: weight 0 at or below `low`, 1 at or above `high` for a bright object
// (swapped for a dark one), linear between.
struct GradedBinarization {
  int low = 0;     // bright: at or below, background (weight 0); dark: object (weight 1)
  int high = 255;  // bright: at or above, object (weight 1); dark: background (weight 0)
  ObjectPolarity polarity = ObjectPolarity::bright;
  bool valid() const { return 0 <= low && low < high && high <= 255; }
};

// How the foreground mask of a row is built; all give bit-identical moments. scalar is portable
// and always available; the others exist only where the compiler and the CPU support them.
enum class MaskScan : std::uint8_t { scalar, sse2, avx2 };

class DenseMomentEngine {
 public:
  // Tables for camera.width × camera.height images; throws std::invalid_argument on a
  // non-positive size or focal length.
  explicit DenseMomentEngine(const CameraIntrinsics& camera);

  // Throws std::invalid_argument unless gray is CV_8UC1 of the camera's size; any row stride
  // (e.g. an ROI view) is accepted. Does not allocate.
  MomentSet<double> compute(const cv::Mat& gray, const Binarization& binarization) const;
  MomentSet<double> compute(const cv::Mat& gray, const Binarization& binarization,
                            MaskScan scan) const;  // also throws if !available(scan)

  // Graded moments in one pass, equal to the mean of compute(gray, {t, polarity}) over
  // t = low … high − 1 up to rounding. Throws as compute does and on !binarization.valid().
  // Does not allocate; all scans give bit-identical moments.
  MomentSet<double> compute_graded(const cv::Mat& gray, const GradedBinarization& binarization) const;
  MomentSet<double> compute_graded(const cv::Mat& gray, const GradedBinarization& binarization, MaskScan scan) const;

  static bool available(MaskScan scan);
  static MaskScan fastest_available();

  int width() const { return width_; }
  int height() const { return height_; }

  // 8 doubles per column boundary so that one transition reads one cache line:
  // e[i] = X_i(k − ½) for i <= 6, e[7] = 0.
  struct alignas(64) ColumnPowers {
    std::array<double, 8> e;
  };
  using RowPowers = std::array<double, kMaxMomentOrder + 1>;  // Y_j(v), j <= 6

 private:
  void check_input(const cv::Mat& gray, MaskScan scan, const char* caller) const;

  int width_;
  int height_;
  MaskScan fastest_;
  std::vector<ColumnPowers> columns_;  // width + 1 boundaries k = 0 … width
  std::vector<RowPowers> rows_;        // height rows
};

// Otsu's threshold of a CV_8UC1 image: the level t maximising the between-class variance of
// {value <= t} and {value > t}, computed as cv::threshold(…, THRESH_OTSU) does, so that both
// return the same t (0 for a constant image). Throws std::invalid_argument on another type or an
// empty image.
int otsu_threshold(const cv::Mat& gray);

}  // namespace vservo
