#include "vservo/host/graded_moments.hpp"

#include <array>
#include <cmath>
#include <cstdint>

namespace vservo {

namespace {

constexpr int kLevels = 256;
using Histogram = std::array<std::int64_t, kLevels>;

Histogram histogram_of(const cv::Mat& gray) {
  Histogram h{};
  for (int v = 0; v < gray.rows; ++v) {
    const auto* pixels = gray.ptr<std::uint8_t>(v);
    for (int u = 0; u < gray.cols; ++u) ++h[pixels[u]];
  }
  return h;
}

// The q-quantile level of the histogram restricted to [first, last].
int quantile(const Histogram& h, int first, int last, double q) {
  std::int64_t total = 0;
  for (int i = first; i <= last; ++i) total += h[static_cast<std::size_t>(i)];
  const auto target = static_cast<std::int64_t>(std::ceil(q * static_cast<double>(total)));
  std::int64_t seen = 0;
  for (int i = first; i <= last; ++i) {
    seen += h[static_cast<std::size_t>(i)];
    if (seen >= target && seen > 0) return i;
  }
  return last;
}

struct ClassLevel {
  int median = 0;
  double sigma = 0.0;  // noise standard deviation around the median
};

// The class's level is its median. Its noise: 1.4826 · MAD estimates a Gaussian σ, but the MAD of
// integer levels is an integer, so for σ ≈ 2 it reads 1 or 2 and σ̂ is off by up to 30 %. The
// standard deviation of the pixels within a window of max(3, 5 σ̂) levels around the median is
// exact to the rounding (σ² + 1/12) and still ignores the boundary pixels farther out.
ClassLevel class_level(const Histogram& h, int first, int last) {
  ClassLevel c;
  c.median = quantile(h, first, last, 0.5);
  Histogram deviations{};
  for (int i = first; i <= last; ++i) {
    deviations[static_cast<std::size_t>(std::abs(i - c.median))] += h[static_cast<std::size_t>(i)];
  }
  const double mad_sigma = 1.4826 * quantile(deviations, 0, kLevels - 1, 0.5);
  const int window = static_cast<int>(std::ceil(std::max(3.0, 5.0 * mad_sigma)));
  double count = 0.0;
  double sum_squares = 0.0;
  for (int i = std::max(first, c.median - window); i <= std::min(last, c.median + window); ++i) {
    const auto n = static_cast<double>(h[static_cast<std::size_t>(i)]);
    count += n;
    sum_squares += n * (i - c.median) * (i - c.median);
  }
  c.sigma = count > 0.0 ? std::sqrt(sum_squares / count) : 0.0;
  return c;
}

}  // namespace

GradedBinarization graded_binarization(const cv::Mat& gray, ObjectPolarity polarity, double noise_sigmas,
                                       int min_span) {
  const int t = otsu_threshold(gray);
  const Histogram h = histogram_of(gray);
  const ClassLevel dark = class_level(h, 0, t);
  const ClassLevel bright = t + 1 < kLevels ? class_level(h, t + 1, kLevels - 1) : ClassLevel{t, 0.0};
  GradedBinarization g;
  g.polarity = polarity;
  // Bright object: background is the dark class. Dark object: the roles swap, the formula doesn't.
  g.low = static_cast<int>(std::ceil(dark.median + noise_sigmas * dark.sigma));
  g.high = static_cast<int>(std::floor(bright.median - noise_sigmas * bright.sigma));
  if (g.high - g.low < min_span || g.low < 0 || g.high > kLevels - 1) {
    g.low = t;
    g.high = t + 1;
  }
  return g;
}

MomentSet<double> graded_dense_moments(const DenseMomentEngine& engine, const cv::Mat& gray,
                                       const GradedBinarization& binarization) {
  return engine.compute_graded(gray, binarization);
}

}  // namespace vservo
