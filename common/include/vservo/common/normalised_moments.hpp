// A moment set as the wire carries it (docs/protocol.md, "Moment encoding"): scale-free and O(1)
// in every entry, so that one fixed-point word holds it.
//
//   centroid (xg, yg) = (m10, m01) / m00          spread r² = (μ20 + μ02) / m00
//   η_ij = μ_ij / (m00 r^(i+j))                     (η00 = 1, η10 = η01 = 0, η20 + η02 = 1)
//   a = m00 (dense) or μ20 + μ02 = m00 r² (points): the area-like feature of Tahri & Chaumette 2005,
//       as mantissa · 2^exponent, since it spans decades (10⁻³ … 4096) that no Q format holds.
//
// The η are the moments of the object in the coordinates u = (x − xg)/r, v = (y − yg)/r, per unit
// of m00: the features and their interaction rows are computed from them directly
// (core/normalised_features.hpp), never through the raw moments, whose orders 3…6 underflow a
// 32-bit word (docs/math.md, "Fixed point").
#pragma once

#include <cmath>

#include "vservo/common/centred_moments.hpp"
#include "vservo/common/moment_set.hpp"

namespace vservo {

// mantissa · 2^exponent, the mantissa in [1, 2) when built by the functions below.
template <typename S>
struct BinaryScaled {
  S mantissa = S(1);
  int exponent = 0;
};

// x · 2^k by exact doublings and halvings (a halving of a fixed-point value rounds by ½ ulp).
template <typename S>
S times_power_of_two(S x, int k) {
  for (; k > 0; --k) x = x * S(2);
  for (; k < 0; ++k) x = x * S(0.5);
  return x;
}

// a / b of two binary-scaled values as one scalar: (mantissa ratio in (½, 2)) · 2^(Δ exponent).
template <typename S>
S ratio(const BinaryScaled<S>& a, const BinaryScaled<S>& b) {
  return times_power_of_two(a.mantissa / b.mantissa, a.exponent - b.exponent);
}

template <typename S>
struct NormalisedMoments {
  MomentKind kind = MomentKind::dense;
  S xg = S(0);
  S yg = S(0);
  S r = S(1);          // sqrt((μ20 + μ02) / m00)
  S inverse_r = S(1);  // 1 / r, held apart: in fixed point it has far more significant bits than r
  BinaryScaled<S> area{};
  MomentArray<S> eta{};  // η_ij at moment_index(i, j), orders 0 … 6
};

// The floating-point construction from raw moments (the host, and the tests' oracle). False when
// the set has no area or no spread.
template <typename S>
bool normalise_moments(const MomentSet<S>& moments, NormalisedMoments<S>& out) {
  using std::frexp;
  using std::sqrt;
  const S m00 = moments.m[0];
  if (!(m00 > S(0))) return false;
  const MomentArray<S> centred = centred_moments(moments.m, kMaxMomentOrder);
  const S spread = (mu(centred, 2, 0) + mu(centred, 0, 2)) / m00;
  if (!(spread > S(0))) return false;
  out.kind = moments.kind;
  out.xg = moments.m[moment_index(1, 0)] / m00;
  out.yg = moments.m[moment_index(0, 1)] / m00;
  out.r = sqrt(spread);
  out.inverse_r = S(1) / out.r;
  const S a = moments.kind == MomentKind::dense ? m00 : m00 * spread;
  int exponent = 0;
  const S fraction = frexp(a, &exponent);  // a = fraction · 2^exponent, fraction in [½, 1)
  out.area = {S(2) * fraction, exponent - 1};
  S scale = m00;  // m00 r^n
  for (int n = 0; n <= kMaxMomentOrder; ++n) {
    for (int j = 0; j <= n; ++j) {
      const auto k = static_cast<std::size_t>(moment_index(n - j, j));
      out.eta[k] = n == 1 ? S(0) : centred[k] / scale;
    }
    scale = scale * out.r;
  }
  out.eta[0] = S(1);
  return true;
}

}  // namespace vservo
