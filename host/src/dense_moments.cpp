#include "vservo/host/dense_moments.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
// AVX2 is compiled per function (gnu::target) and chosen at run time, so the library still runs
// on CPUs without it.
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define VSERVO_DENSE_MOMENTS_AVX2 1
#include <immintrin.h>
#endif

namespace vservo {

namespace {

using ColumnPowers = DenseMomentEngine::ColumnPowers;
using RowPowers = DenseMomentEngine::RowPowers;

constexpr std::size_t kPowers = kMaxMomentOrder + 1;
constexpr int kWordBits = 64;
// A row is scanned in chunks of this many mask words, so the mask lives on the stack whatever
// the width.
constexpr int kChunkWords = 64;
constexpr int kChunkColumns = kChunkWords * kWordBits;

constexpr std::uint64_t low_bits(int count) {
  return count >= kWordBits ? ~std::uint64_t{0} : (std::uint64_t{1} << static_cast<unsigned>(count)) - 1;
}

// Fills ceil(n / 64) words with bit k = (p[k] >= lo), bits from n on cleared. lo >= 1.
using MaskBuilder = void (*)(const std::uint8_t* p, int n, std::uint8_t lo, std::uint64_t* words);

void build_mask_scalar(const std::uint8_t* p, int n, std::uint8_t lo, std::uint64_t* words) {
  for (int first = 0; first < n; first += kWordBits) {
    const int count = std::min(kWordBits, n - first);
    std::uint64_t word = 0;
    for (int k = 0; k < count; ++k) word |= static_cast<std::uint64_t>(p[first + k] >= lo) << static_cast<unsigned>(k);
    *words++ = word;
  }
}

#if defined(__SSE2__)
// SSE2 has no unsigned byte compare: v >= lo ⟺ max(v, lo) == v.
inline std::uint64_t mask16_sse2(const std::uint8_t* p, __m128i lo) {
  // The unaligned-load intrinsic takes a __m128i* whatever the data: its documented calling convention.
  // NOLINTNEXTLINE(cppcoreguidelines-pro-type-reinterpret-cast)
  const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p));
  return static_cast<std::uint32_t>(_mm_movemask_epi8(_mm_cmpeq_epi8(_mm_max_epu8(v, lo), v)));
}

inline std::uint64_t mask64_sse2(const std::uint8_t* p, __m128i lo) {
  return mask16_sse2(p, lo) | mask16_sse2(p + 16, lo) << 16 | mask16_sse2(p + 32, lo) << 32 |
         mask16_sse2(p + 48, lo) << 48;
}

void build_mask_sse2(const std::uint8_t* p, int n, std::uint8_t lo, std::uint64_t* words) {
  const __m128i lo16 = _mm_set1_epi8(static_cast<char>(lo));
  int first = 0;
  for (; first + kWordBits <= n; first += kWordBits) *words++ = mask64_sse2(p + first, lo16);
  if (first < n) {  // the tail is copied, not over-read: the row may end the allocation
    alignas(16) std::uint8_t tail[kWordBits] = {};
    std::memcpy(tail, p + first, static_cast<std::size_t>(n - first));
    *words = mask64_sse2(tail, lo16) & low_bits(n - first);
  }
}
#endif

#if defined(VSERVO_DENSE_MOMENTS_AVX2)
[[gnu::target("avx2")]] inline std::uint64_t mask32_avx2(const std::uint8_t* p, __m256i lo) {
  // As above, for the AVX2 load.
  // NOLINTNEXTLINE(cppcoreguidelines-pro-type-reinterpret-cast)
  const __m256i v = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p));
  return static_cast<std::uint32_t>(
      _mm256_movemask_epi8(_mm256_cmpeq_epi8(_mm256_max_epu8(v, lo), v)));
}

[[gnu::target("avx2")]] inline std::uint64_t mask64_avx2(const std::uint8_t* p, __m256i lo) {
  return mask32_avx2(p, lo) | mask32_avx2(p + 32, lo) << 32;
}

[[gnu::target("avx2")]] void build_mask_avx2(const std::uint8_t* p, int n, std::uint8_t lo,
                                             std::uint64_t* words) {
  const __m256i lo32 = _mm256_set1_epi8(static_cast<char>(lo));
  int first = 0;
  for (; first + kWordBits <= n; first += kWordBits) *words++ = mask64_avx2(p + first, lo32);
  if (first < n) {
    alignas(32) std::uint8_t tail[kWordBits] = {};
    std::memcpy(tail, p + first, static_cast<std::size_t>(n - first));
    *words = mask64_avx2(tail, lo32) & low_bits(n - first);
  }
}
#endif

MaskBuilder mask_builder(MaskScan scan) {
  switch (scan) {
#if defined(__SSE2__)
    case MaskScan::sse2:
      return build_mask_sse2;
#endif
#if defined(VSERVO_DENSE_MOMENTS_AVX2)
    case MaskScan::avx2:
      return build_mask_avx2;
#endif
    default:
      return build_mask_scalar;
  }
}

// Two doubles in one register (GCC/Clang vector extension: SSE2 on x86-64, NEON on AArch64,
// scalar code elsewhere). Lane arithmetic is plain IEEE, so results do not depend on the target.
typedef double DoublePair __attribute__((vector_size(16)));
constexpr std::size_t kPairs = 4;  // the 8 doubles of a ColumnPowers
using PowerPairs = std::array<DoublePair, kPairs>;

DoublePair load_pair(const double* p) {
  DoublePair pair;
  std::memcpy(&pair, p, sizeof pair);
  return pair;
}

// The x-power integrals S_i of one row, summed boundary by boundary: run [a, b] adds
// E[b + 1] − E[a], and boundaries alternate between a run start (−) and a run end (+).
class RowIntegrals {
 public:
  explicit RowIntegrals(const ColumnPowers* columns) : columns_(columns) {}

  // word: foreground bits of columns first … first + 63; bit k of `boundaries` is set where
  // column k differs from column k − 1, the one before bit 0 coming from the previous word.
  void add_word(std::uint64_t word, int first) {
    std::uint64_t boundaries = word ^ ((word << 1) | carry_);
    carry_ = word >> static_cast<unsigned>(kWordBits - 1);
    while (boundaries != 0) {
      add_boundary(first + __builtin_ctzll(boundaries));
      boundaries &= boundaries - 1;
    }
  }

  void finish(int width) {  // a run reaching the last column ends at boundary `width`
    if (carry_ != 0) add_boundary(width);
  }

  void add_boundary(int k) {
    const double* e = columns_[k].e.data();
    for (std::size_t q = 0; q < kPairs; ++q) s_[q] += sign_ * load_pair(e + 2 * q);
    sign_ = -sign_;
    empty_ = false;
  }

  // Column u alone with weight w: w · [X_i(u + ½) − X_i(u − ½)]. Leaves the run state alone, so
  // it may come between a run's two boundaries.
  void add_pixel(int u, double weight) {
    const double* before = columns_[u].e.data();
    const double* after = columns_[u + 1].e.data();
    for (std::size_t q = 0; q < kPairs; ++q) {
      s_[q] += weight * (load_pair(after + 2 * q) - load_pair(before + 2 * q));
    }
    empty_ = false;
  }

  bool empty() const { return empty_; }
  const PowerPairs& s() const { return s_; }  // lanes S_0 … S_6, 0

 private:
  const ColumnPowers* columns_;
  PowerPairs s_{};
  double sign_ = -1.0;
  std::uint64_t carry_ = 0;
  bool empty_ = true;
};

// m_ij = Σ_v S_i(v) Y_j(v), kept as the full 7 × 8 product (lane i of row j) because whole
// vectors are cheaper than the triangle i + j <= 6; the triangle is read out at the end.
class MomentAccumulator {
 public:
  void add_row(const PowerPairs& s, const RowPowers& y) {
    for (std::size_t j = 0; j < kPowers; ++j) {
      for (std::size_t q = 0; q < kPairs; ++q) sums_[j][q] += y[j] * s[q];
    }
  }

  void read_out(MomentArray<double>& m) const {
    for_each_moment(kMaxMomentOrder, [&](int i, int j, int index) {
      const DoublePair& pair = sums_[static_cast<std::size_t>(j)][static_cast<std::size_t>(i / 2)];
      m[static_cast<std::size_t>(index)] = pair[i % 2];
    });
  }

 private:
  std::array<PowerPairs, kPowers> sums_{};
};

// Which pixels are foreground: value >= lo, complemented for dark objects.
struct Foreground {
  std::uint8_t lo;
  std::uint64_t invert;
};

void scan_image(const cv::Mat& gray, const ColumnPowers* columns, const RowPowers* rows,
                Foreground fg, MaskBuilder build, MomentAccumulator& moments) {
  std::array<std::uint64_t, kChunkWords> words{};
  for (int v = 0; v < gray.rows; ++v) {
    const auto* pixels = gray.ptr<std::uint8_t>(v);
    RowIntegrals row(columns);
    for (int chunk = 0; chunk < gray.cols; chunk += kChunkColumns) {
      const int n = std::min(kChunkColumns, gray.cols - chunk);
      build(pixels + chunk, n, fg.lo, words.data());
      for (int w = 0; w * kWordBits < n; ++w) {
        const int first = w * kWordBits;
        const std::uint64_t word =
            (words[static_cast<std::size_t>(w)] ^ fg.invert) & low_bits(n - first);
        row.add_word(word, chunk + first);
      }
    }
    row.finish(gray.cols);
    if (!row.empty()) moments.add_row(row.s(), rows[v]);
  }
}

// A graded pass: the band low < I < high is (I >= low + 1) and not (I >= high); the full-weight
// class is I >= high (bright) or not I >= low + 1 (dark); a band pixel's weight is
// (I − low) / span (bright) or (high − I) / span (dark), i.e. sign · (I − origin) / span.
struct GradedLevels {
  std::uint8_t above_low;  // low + 1
  std::uint8_t high;
  bool dark;
  int origin;
  double sign_per_span;
};

GradedLevels graded_levels(const GradedBinarization& g) {
  const bool dark = g.polarity == ObjectPolarity::dark;
  const double span = g.high - g.low;
  return GradedLevels{static_cast<std::uint8_t>(g.low + 1), static_cast<std::uint8_t>(g.high), dark,
                      dark ? g.high : g.low, (dark ? -1.0 : 1.0) / span};
}

using ChunkMask = std::array<std::uint64_t, kChunkWords>;

struct GradedChunk {
  const std::uint8_t* pixels;  // the chunk's first column
  int first;                   // its column in the row
  int n;                       // its width
  const ChunkMask& above_low;
  const ChunkMask& at_high;
};

void add_graded_chunk(const GradedChunk& c, const GradedLevels& levels, RowIntegrals& row) {
  for (int w = 0; w * kWordBits < c.n; ++w) {
    const int first = w * kWordBits;
    const std::uint64_t above_low = c.above_low[static_cast<std::size_t>(w)];
    const std::uint64_t at_high = c.at_high[static_cast<std::size_t>(w)];
    row.add_word(levels.dark ? ~above_low & low_bits(c.n - first) : at_high, c.first + first);
    for (std::uint64_t band = above_low & ~at_high; band != 0; band &= band - 1) {
      const int u = first + __builtin_ctzll(band);
      row.add_pixel(c.first + u, levels.sign_per_span * (c.pixels[u] - levels.origin));
    }
  }
}

void scan_image_graded(const cv::Mat& gray, const ColumnPowers* columns, const RowPowers* rows,
                       const GradedLevels& levels, MaskBuilder build, MomentAccumulator& moments) {
  ChunkMask above_low{};
  ChunkMask at_high{};
  for (int v = 0; v < gray.rows; ++v) {
    const auto* pixels = gray.ptr<std::uint8_t>(v);
    RowIntegrals row(columns);
    for (int chunk = 0; chunk < gray.cols; chunk += kChunkColumns) {
      const int n = std::min(kChunkColumns, gray.cols - chunk);
      build(pixels + chunk, n, levels.above_low, above_low.data());
      // high >= low + 1, so at_high ⊆ above_low: a chunk of background needs no second scan.
      const auto words = static_cast<std::ptrdiff_t>((n + kWordBits - 1) / kWordBits);
      if (std::any_of(above_low.begin(), above_low.begin() + words, [](std::uint64_t w) { return w != 0; })) {
        build(pixels + chunk, n, levels.high, at_high.data());
      } else {
        std::fill_n(at_high.begin(), words, std::uint64_t{0});
      }
      add_graded_chunk(GradedChunk{pixels + chunk, chunk, n, above_low, at_high}, levels, row);
    }
    row.finish(gray.cols);
    if (!row.empty()) moments.add_row(row.s(), rows[v]);
  }
}

void add_full_image(int width, int height, const ColumnPowers* columns, const RowPowers* rows,
                    MomentAccumulator& moments) {
  RowIntegrals row(columns);
  row.add_boundary(0);
  row.add_boundary(width);
  for (int v = 0; v < height; ++v) moments.add_row(row.s(), rows[v]);
}

// X_i(t) = t^(i+1) / (i+1), i <= 6, and 0 in the padding slot.
ColumnPowers antiderivative_powers(double t) {
  ColumnPowers p{};
  double power = t;
  for (std::size_t i = 0; i < kPowers; ++i) {
    p.e[i] = power / static_cast<double>(i + 1);
    power *= t;
  }
  return p;
}

// Y_j = (b^(j+1) − a^(j+1)) / (j+1) for b = a + h, written as h Σ_k a^k b^(j−k) / (j+1) so that
// the difference of two nearly equal powers is never formed.
RowPowers row_integral_powers(double a, double h) {
  const double b = a + h;
  RowPowers y{};
  for (std::size_t j = 0; j < kPowers; ++j) {
    double sum = 0.0;
    double a_power = 1.0;
    for (std::size_t k = 0; k <= j; ++k) {
      double b_power = 1.0;
      for (std::size_t l = k; l < j; ++l) b_power *= b;
      sum += a_power * b_power;
      a_power *= a;
    }
    y[j] = h * sum / static_cast<double>(j + 1);
  }
  return y;
}

#if defined(__SSE2__)
constexpr bool kCompiledWithSse2 = true;
#else
constexpr bool kCompiledWithSse2 = false;
#endif

bool cpu_has_avx2() {
#if defined(VSERVO_DENSE_MOMENTS_AVX2)
  __builtin_cpu_init();  // idempotent; needed if this runs from a static initialiser
  return static_cast<int>(__builtin_cpu_supports("avx2")) != 0;
#else
  return false;
#endif
}

}  // namespace

DenseMomentEngine::DenseMomentEngine(const CameraIntrinsics& camera)
    : width_(camera.width), height_(camera.height), fastest_(fastest_available()) {
  if (width_ <= 0 || height_ <= 0) {
    throw std::invalid_argument("DenseMomentEngine: image size must be positive");
  }
  if (!(camera.px > 0.0) || !(camera.py > 0.0) || !std::isfinite(camera.px) ||
      !std::isfinite(camera.py)) {
    throw std::invalid_argument("DenseMomentEngine: focal lengths must be positive and finite");
  }
  columns_.reserve(static_cast<std::size_t>(width_) + 1);
  for (int k = 0; k <= width_; ++k) {
    columns_.push_back(antiderivative_powers(camera.normalised_x(k - 0.5)));
  }
  rows_.reserve(static_cast<std::size_t>(height_));
  for (int v = 0; v < height_; ++v) {
    rows_.push_back(row_integral_powers(camera.normalised_y(v - 0.5), 1.0 / camera.py));
  }
}

bool DenseMomentEngine::available(MaskScan scan) {
  switch (scan) {
    case MaskScan::scalar:
      return true;
    case MaskScan::sse2:
      return kCompiledWithSse2;
    case MaskScan::avx2:
      return cpu_has_avx2();
  }
  return false;
}

MaskScan DenseMomentEngine::fastest_available() {
  if (available(MaskScan::avx2)) return MaskScan::avx2;
  if (available(MaskScan::sse2)) return MaskScan::sse2;
  return MaskScan::scalar;
}

MomentSet<double> DenseMomentEngine::compute(const cv::Mat& gray,
                                             const Binarization& binarization) const {
  return compute(gray, binarization, fastest_);
}

void DenseMomentEngine::check_input(const cv::Mat& gray, MaskScan scan, const char* caller) const {
  // The message is built only on failure: the computations do not allocate.
  const auto fail = [caller](const std::string& what) {
    throw std::invalid_argument(std::string("DenseMomentEngine::") + caller + ": " + what);
  };
  if (gray.type() != CV_8UC1 || gray.dims != 2) fail("image must be CV_8UC1");
  if (gray.cols != width_ || gray.rows != height_) {
    fail("image is " + std::to_string(gray.cols) + "x" + std::to_string(gray.rows) + ", engine expects " +
         std::to_string(width_) + "x" + std::to_string(height_));
  }
  if (!available(scan)) fail("mask scan not available here");
}

MomentSet<double> DenseMomentEngine::compute(const cv::Mat& gray, const Binarization& binarization,
                                             MaskScan scan) const {
  check_input(gray, scan, "compute");
  MomentSet<double> moments;
  moments.kind = MomentKind::dense;
  // The bright class {value > t} is {value >= t + 1}; outside 0 <= t <= 254 it is all or nothing,
  // which the byte compare cannot express, so those cases are settled here.
  const int t = binarization.threshold;
  const bool dark = binarization.polarity == ObjectPolarity::dark;
  MomentAccumulator sums;
  if (t < 0 || t >= 255) {
    const bool bright_class_is_everything = t < 0;
    if (bright_class_is_everything != dark) {
      add_full_image(width_, height_, columns_.data(), rows_.data(), sums);
    }
  } else {
    const Foreground fg{static_cast<std::uint8_t>(t + 1), dark ? ~std::uint64_t{0} : 0};
    scan_image(gray, columns_.data(), rows_.data(), fg, mask_builder(scan), sums);
  }
  sums.read_out(moments.m);
  return moments;
}

MomentSet<double> DenseMomentEngine::compute_graded(const cv::Mat& gray, const GradedBinarization& binarization) const {
  return compute_graded(gray, binarization, fastest_);
}

MomentSet<double> DenseMomentEngine::compute_graded(const cv::Mat& gray, const GradedBinarization& binarization,
                                                    MaskScan scan) const {
  check_input(gray, scan, "compute_graded");
  if (!binarization.valid()) {
    throw std::invalid_argument("DenseMomentEngine::compute_graded: need 0 <= low < high <= 255");
  }
  MomentAccumulator sums;
  scan_image_graded(gray, columns_.data(), rows_.data(), graded_levels(binarization), mask_builder(scan), sums);
  MomentSet<double> moments;
  moments.kind = MomentKind::dense;
  sums.read_out(moments.m);
  return moments;
}

// Otsu 1979: maximise q1 q2 (μ1 − μ2)² over t, where class 1 is {value <= t}. The arithmetic,
// including the FLT_EPSILON guard against near-empty classes and the strict '>' that keeps the
// first maximum, follows OpenCV's getThreshVal_Otsu so that ties and rounding resolve alike.
int otsu_threshold(const cv::Mat& gray) {
  if (gray.type() != CV_8UC1 || gray.dims != 2 || gray.empty()) {
    throw std::invalid_argument("otsu_threshold: image must be a non-empty CV_8UC1");
  }
  constexpr int kLevels = 256;
  std::array<std::int64_t, kLevels> histogram{};
  for (int v = 0; v < gray.rows; ++v) {
    const auto* pixels = gray.ptr<std::uint8_t>(v);
    for (int u = 0; u < gray.cols; ++u) ++histogram[pixels[u]];
  }

  const double scale = 1.0 / (static_cast<double>(gray.cols) * static_cast<double>(gray.rows));
  double mean = 0.0;
  for (int i = 0; i < kLevels; ++i) {
    mean += i * static_cast<double>(histogram[static_cast<std::size_t>(i)]);
  }
  mean *= scale;

  double q1 = 0.0;     // weight of class 1
  double mean1 = 0.0;  // its mean
  double best_variance = 0.0;
  int best = 0;
  for (int i = 0; i < kLevels; ++i) {
    const double p = static_cast<double>(histogram[static_cast<std::size_t>(i)]) * scale;
    mean1 *= q1;  // back to the unnormalised first moment before q1 grows
    q1 += p;
    const double q2 = 1.0 - q1;
    if (std::min(q1, q2) < FLT_EPSILON || std::max(q1, q2) > 1.0 - FLT_EPSILON) continue;
    mean1 = (mean1 + i * p) / q1;
    const double mean2 = (mean - q1 * mean1) / q2;
    const double variance = q1 * q2 * (mean1 - mean2) * (mean1 - mean2);
    if (variance > best_variance) {
      best_variance = variance;
      best = i;
    }
  }
  return best;
}

}  // namespace vservo
