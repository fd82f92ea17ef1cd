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
