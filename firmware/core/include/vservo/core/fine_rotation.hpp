// The Jacobi rotation of an exact (fixed-point) scalar's columns with its cosine and sine held at
// 30 fraction bits, whatever the scalar's F (jacobi_svd.hpp's sweeps).
//
// Why finer than the scalar: near convergence a pair (p, q) with squared norms α ≫ β needs the
// angle t ≈ γ/(α − β), and γ at the orthogonality tolerance Rows ε √(αβ) makes that 6 ε √(β/α):
// below one ulp of the scalar once α > 36 β. Rounded to the scalar's ulp the rotation overshoots,
// γ changes sign, and the pair is rotated back and forth for ever (seen on the ½(L* + L) of a
// 30-point set in Q15.16, α/β = 720: fixed_core_test). At 2⁻³⁰ the angle is resolved 2^(F−30) of
// an ulp finely (Q11.20: a thousandth), which keeps a step's residue down to the rounding of the
// rotated coefficients themselves for α/β up to 10⁶ (cond 10³, the law's bound).
//
// Each new coefficient c·m_p − s·m_q is then exact in 64 bits and rounded once: within ½ ulp.
#pragma once

#include <cstdint>

#include <Eigen/Core>

#include "vservo/common/kernel.hpp"
#include "vservo/fixed/fixed_point.hpp"

namespace vservo {

inline constexpr int kFineRotationBits = 30;
inline constexpr std::int64_t kFineOne = std::int64_t{1073741824};  // 1 = 2³⁰ units of 2⁻³⁰

// c = cos θ, s = sin θ in units of 2⁻³⁰: words, so that each product with a coefficient is one
// 32 × 32 → 64-bit multiply.
struct FineRotation {
  std::int32_t c;
  std::int32_t s;
};

namespace detail {

// a · b / 2³⁰ rounded, for |a|, |b| ≤ 2³¹.
constexpr std::int64_t fine_product(std::int64_t a, std::int64_t b) noexcept {
  return fixed::detail::round_shift(a * b, kFineRotationBits);
}

// The small rotation from h = γ/(β − α), |h| ≤ 2⁻⁵, in units of 2⁻³⁰: the series of
// t = tan(½ atan 2h) = h − h³ + 2h⁵ − 5h⁷ + … and c = (1 + t²)^(−½) = 1 − t²/2 + 3t⁴/8 − 5t⁶/16 + …,
// both alternating with decreasing terms, so the first term left out bounds the error:
// 5h⁷ ≤ 2^−32.7 and 5t⁶/16 ≤ 2^−31.7, beside the products' roundings (½ · 2⁻³⁰ each): c and s within
// 2⁻²⁸ of cos θ and sin θ (fine_rotation_test).
constexpr FineRotation small_fine_rotation(std::int64_t h) noexcept {
  const std::int64_t h2 = fine_product(h, h);
  const std::int64_t h3 = fine_product(h2, h);
  const std::int64_t h5 = fine_product(h3, h2);
  const std::int64_t t = h - h3 + 2 * h5;
  const std::int64_t t2 = fine_product(t, t);
  const std::int64_t t4 = fine_product(t2, t2);
  const std::int64_t c = kFineOne - fixed::detail::round_shift(t2, 1) + fixed::detail::round_shift(3 * t4, 3);
  // c ≤ 2³⁰ and |s| < 2²⁶ (|θ| < 2⁻⁴): both words.
  return {static_cast<std::int32_t>(c), static_cast<std::int32_t>(fine_product(c, t))};
}

}  // namespace detail

// The rotation that makes columns p, q (squared norms α, β, dot product γ ≠ 0) orthogonal, the
// smaller root (|θ| ≤ π/4). For |τ| = |2γ/(β − α)| ≤ 2⁻⁴ — every rotation of a warm-started step
// but the first few of a servo — by the series from h = τ/2, its one division at 30 bits; a larger
// angle by the closed form in the scalar (`closed_form`: jacobi_svd.hpp's, given α, β, γ), shifted
// to 30 bits: far from convergence the next rotations correct its rounding.
template <typename S, typename ClosedForm>
FineRotation fine_jacobi_rotation(const S& alpha, const S& beta, const S& gamma, ClosedForm closed_form) {
  static_assert(S::kFractionBits <= kFineRotationBits, "the closed form's c, s shift up to 30 bits");
  using fixed::detail::magnitude;
  const std::int64_t difference = std::int64_t{beta.raw()} - std::int64_t{alpha.raw()};
  const std::uint64_t g = magnitude(gamma.raw());
  const std::uint64_t d = magnitude(difference);
  if (d != 0 && 32 * g <= d) {
    // |h| · 2³⁰ = g · 2³⁰ / d ≤ 2²⁵ rounded, in two word divisions: the dividend is below 2⁶², and
    // d < 2³² (α, β are squared norms in [0, 2³¹)).
    const std::uint64_t dividend = (g << static_cast<unsigned>(kFineRotationBits)) + d / 2;
    const std::uint32_t quotient = fixed::detail::divide_narrow(dividend, static_cast<std::uint32_t>(d)).quotient;
    const bool negative = (gamma.raw() < 0) != (difference < 0);
    return detail::small_fine_rotation(negative ? -std::int64_t{quotient} : std::int64_t{quotient});
  }
  const auto rotation = closed_form(alpha, beta, gamma);
  // |c|, |s| ≤ 1 (to their rounding: 2^F + 1 at most), so within a word at 30 bits.
  constexpr int kUp = kFineRotationBits - S::kFractionBits;
  return {static_cast<std::int32_t>(fixed::detail::scale_up(rotation.c.raw(), kUp)),
          static_cast<std::int32_t>(fixed::detail::scale_up(rotation.s.raw(), kUp))};
}

namespace detail {

template <typename S, int Rows, int Cols>
VSERVO_KERNEL void rotate_columns_fine_kernel(Eigen::Matrix<S, Rows, Cols>& m, int p, int q,
                                              const FineRotation& rotation) {
  const std::int64_t c = rotation.c;
  const std::int64_t s = rotation.s;
  for (int r = 0; r < Rows; ++r) {
    const std::int64_t mp = m(r, p).raw();
    const std::int64_t mq = m(r, q).raw();
    // |c|, |s| ≤ 2³⁰ and |m| < 2³¹: each product below 2⁶¹, the two-term sum below 2⁶².
    m(r, p) = S::from_raw(fixed::detail::round_shift_product(c * mp - s * mq, kFineRotationBits));
    m(r, q) = S::from_raw(fixed::detail::round_shift_product(s * mp + c * mq, kFineRotationBits));
  }
}

}  // namespace detail

// (p, q) ← (c p − s q, s p + c q), each coefficient rounded once.
template <typename S, int Rows, int Cols>
void rotate_columns_fine(Eigen::Matrix<S, Rows, Cols>& m, int p, int q, const FineRotation& rotation) {
  detail::rotate_columns_fine_kernel(m, p, q, rotation);
}

}  // namespace vservo
