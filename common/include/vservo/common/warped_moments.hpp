// The moments of a planar region (or point set) seen through a homography, from the region's own
// moments. For x' = (a x + b y + c)/w, y' = (d x + e y + f)/w, w = g x + h y + 1 (H = [a b c; d e f;
// g h 1]), the area element is det(H)/w³ dx dy, so
//
//   m'_pq = det(H) ∫_D (a x + b y + c)^p (d x + e y + f)^q w^−(p+q+3) dx dy        (dense)
//   m'_pq =        Σ_D (a x + b y + c)^p (d x + e y + f)^q w^−(p+q)                 (points)
//
// and w^−n = Σ_k C(−n, k) (g x + h y)^k, the binomial series, converges where |g x + h y| < 1. Each
// term is a polynomial, whose integral is a combination of the moments of D (bivariate_polynomial.hpp);
// moments up to order 6 give the series of m'_pq to degree 6 − (p + q). In the centred, scaled frame
// where vservo uses it the dropped terms reach about 1e-2 of the order-3 and order-4 moments at 30°
// of tilt and 3e-2 at 45° (for objects of a few cm at 0.5 m; they grow with the size), and they
// vanish with (g, h): the moments of D itself (H affine) are exact.
// [`warped_moments_test`: against the exact moments of the warped polygon.]
#pragma once

#include <array>
#include <cstddef>

#include "vservo/common/bivariate_polynomial.hpp"
#include "vservo/common/centred_moments.hpp"
#include "vservo/common/moment_set.hpp"

namespace vservo {

inline constexpr int kWarpedOrder = 4;  // the moments predicted: orders 0 … 4
inline constexpr int kWarpedMomentCount = (kWarpedOrder + 1) * (kWarpedOrder + 2) / 2;

// H's eight free entries, row-major, H(2, 2) = 1.
template <typename T>
using HomographyEntries = std::array<T, 8>;

template <typename T, typename S>
std::array<T, kWarpedMomentCount> warped_moments(const HomographyEntries<T>& h, const MomentSet<S>& region) {
  const bool dense = region.kind == MomentKind::dense;
  using Polynomial = BivariatePolynomial<T>;
  const T det = h[0] * (h[4] - h[5] * h[7]) - h[1] * (h[3] - h[5] * h[6]) + h[2] * (h[3] * h[7] - h[4] * h[6]);
  std::array<T, kWarpedMomentCount> out{};
  Polynomial term;  // one polynomial, multiplied in place: the Cortex-M stack holds no other
  for_each_moment(kWarpedOrder, [&](int p, int q, int index) {
    term = Polynomial::constant(T(1));
    for (int k = 0; k < p; ++k) multiply_by_linear(term, h[0], h[1], h[2]);
    for (int k = 0; k < q; ++k) multiply_by_linear(term, h[3], h[4], h[5]);
    const int n = p + q + (dense ? 3 : 0);
    T sum = T(0);
    S coefficient = S(1);  // C(−n, k)
    for (int k = 0; p + q + k <= kMaxMomentOrder; ++k) {
      sum += coefficient * integral(term, region);
      coefficient *= -S(n + k) / S(k + 1);
      if (p + q + k < kMaxMomentOrder) multiply_by_linear(term, h[6], h[7], T(0));
    }
    out[static_cast<std::size_t>(index)] = dense ? det * sum : sum;
  });
  return out;
}

// The moments in the frame x' = (x − x0)/r, y' = (y − y0)/r: a shift, then each m_ij scaled by
// r^−(i+j+2) (dense: the area element scales too) or r^−(i+j) (points).
template <typename S>
MomentSet<S> moments_in_frame(const MomentSet<S>& m, S x0, S y0, S r) {
  MomentSet<S> out;
  out.kind = m.kind;
  out.m = shifted_moments(m.m, -x0, -y0, kMaxMomentOrder);
  const int area = m.kind == MomentKind::dense ? 2 : 0;
  std::array<S, kMaxMomentOrder + 3> scale{};  // r^k
  scale[0] = S(1);
  for (std::size_t k = 1; k < scale.size(); ++k) scale[k] = scale[k - 1] * r;
  for_each_moment(kMaxMomentOrder, [&](int i, int j, int index) {
    out.m[static_cast<std::size_t>(index)] /= scale[static_cast<std::size_t>(i + j + area)];
  });
  return out;
}

}  // namespace vservo
