// Singular value decomposition A = U diag(σ) Vᵀ of a fixed-size matrix (rows >= cols) by one-sided
// Jacobi rotations (Hestenes 1958; Demmel & Veselić, "Jacobi's method is more accurate than QR",
// SIAM J. Matrix Anal. Appl. 13(4), 1992). Chosen for the firmware because it needs no heap, runs a
// bounded number of sweeps whatever the input, is accurate for small singular values, and
// works for any scalar type with +, ×, /, sqrt.
//
// Each rotation makes two columns of W = A V orthogonal; when a whole sweep finds every pair
// orthogonal to working precision, the column norms of W are the singular values.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>

#include <Eigen/Core>
#include "vservo/common/all_finite.hpp"
#include "vservo/core/column_kernels.hpp"
#include "vservo/core/fine_rotation.hpp"
#include "vservo/core/flatten.hpp"

namespace vservo {

// What the sweeps leave: W = A V with orthogonal columns, its column norms σ (descending) and V.
// W = U diag(σ): the left singular vectors are W's columns divided by their norms, which a caller
// that needs only Uᵀ x (the control law: U_kᵀ e = W_kᵀ e / σ_k) never forms.
template <typename S, int Rows, int Cols>
struct JacobiFactors {
  Eigen::Matrix<S, Rows, Cols> w;   // A V
  Eigen::Matrix<S, Cols, 1> sigma;  // W's column norms, the singular values, descending
  Eigen::Matrix<S, Cols, Cols> v;   // right singular vectors (columns)
  int sweeps = 0;
  bool converged = false;
};

template <typename S, int Rows, int Cols>
struct SvdResult {
  Eigen::Matrix<S, Rows, Cols> u;    // left singular vectors (columns), zero for σ = 0
  Eigen::Matrix<S, Cols, 1> sigma;   // singular values, descending
  Eigen::Matrix<S, Cols, Cols> v;    // right singular vectors (columns)
  int sweeps = 0;
  bool converged = false;
};

inline constexpr int kMaxJacobiSweeps = 30;

// Whether columns p, q (squared norms α, β, dot product γ) are orthogonal to working precision:
// |γ| ≤ Rows·ε·‖p‖‖q‖ in floating point, where rounding is relative. In an exact (fixed-point)
// type each product of the dot product rounds by an absolute ½ ε whatever the magnitudes, so the
// residue left by a rotation is about ½ ε (‖p‖₁ + ‖q‖₁) ≤ ½ ε √Rows (‖p‖ + ‖q‖) ≤ ε √(Rows (α + β))
// even between columns whose relative tolerance has fallen below one ulp; without that floor the
// sweeps never end. There the test is |γ| ≤ τ + ½ ε with τ = Rows·ε·√max(αβ, α + β): the tolerance
// to the nearest ulp, as comparing with τ rounded would be (half an ulp less, and a pair whose
// rotations leave a residue just above τ is rotated for ever: seen in the closed loop,
// fixed_core_test). It is decided exactly on the squares in integers, without a square root: with
// γ = g ε (g ≥ 1) and max(αβ, α + β) = m ε, (g − ½)² ε² ≤ Rows² ε² m ε, i.e.
// (2g − 1)² ≤ ⌊4 Rows² m / 2^F⌋ for the integer (2g − 1)².
template <int Rows, typename S>
bool orthogonal_to_working_precision(const S& alpha, const S& beta, const S& gamma) {
  using std::abs;
  using std::sqrt;
  if constexpr (std::numeric_limits<S>::is_exact) {
    static_assert(Rows <= 8, "4 Rows² m stays within 63 bits");
    const S product = alpha * beta;
    const S sum = alpha + beta;
    const std::int64_t m = (product > sum ? product : sum).raw();  // ≥ 0: α, β are squared norms
    const std::int64_t g = abs(gamma).raw();
    if (g == 0) return true;
    // 4 Rows² m < 2⁴⁰: beyond it for any g ≥ 2²⁰, whose (2g − 1)² would not fit the comparison.
    if (g >= std::int64_t{1048576}) return false;
    constexpr auto kFourRowsSquared = static_cast<std::int64_t>(4) * Rows * Rows;
    const auto bound = static_cast<std::int64_t>(static_cast<std::uint64_t>(kFourRowsSquared * m) >>
                                                 static_cast<unsigned>(S::kFractionBits));
    return (2 * g - 1) * (2 * g - 1) <= bound;
  } else {
    return !(abs(gamma) > S(Rows) * Eigen::NumTraits<S>::epsilon() * sqrt(alpha * beta));
  }
}

// The rotation (c, s) = (cos θ, sin θ) that makes columns p, q (squared norms α, β, dot product γ)
// orthogonal.
template <typename S>
struct PlaneRotation {
  S c;
  S s;
};

// tan θ of that rotation: with ζ = cot 2θ = (β − α)/(2γ), t = sign(ζ)/(|ζ| + √(1 + ζ²)), the
// smaller root (|θ| ≤ π/4). In an exact type ζ and ζ² overflow when γ is small, so for |ζ| > 1 it
// uses τ = tan 2θ = 2γ/(β − α) instead, t = τ/(1 + √(1 + τ²)): the same root, every intermediate
// bounded by 2.
template <typename S>
S jacobi_tangent(const S& alpha, const S& beta, const S& gamma) {
  using std::abs;
  using std::sqrt;
  if constexpr (std::numeric_limits<S>::is_exact) {
    const S difference = beta - alpha;
    const S twice_gamma = S(2) * gamma;
    if (abs(difference) > abs(twice_gamma)) {
      const S tau = twice_gamma / difference;
      return tau / (S(1) + sqrt(S(1) + tau * tau));
    }
  }
  const S zeta = (beta - alpha) / (S(2) * gamma);
  return (zeta >= S(0) ? S(1) : S(-1)) / (abs(zeta) + sqrt(S(1) + zeta * zeta));
}

// c = 1/√(1 + t²), s = c t.
template <typename S>
PlaneRotation<S> jacobi_rotation(const S& alpha, const S& beta, const S& gamma) {
  using std::sqrt;
  const S t = jacobi_tangent(alpha, beta, gamma);
  const S c = S(1) / sqrt(S(1) + t * t);
  return {c, c * t};
}

namespace detail {

// The sweeps on W = A V from a start V with orthonormal columns: each rotation R keeps A V R = W R,
// so at the end W = U Σ and A = U Σ Vᵀ with V the start's product with every rotation.
template <typename S, int Rows, int Cols>
VSERVO_FLATTEN JacobiFactors<S, Rows, Cols> jacobi_sweeps(Eigen::Matrix<S, Rows, Cols> w,
                                                          Eigen::Matrix<S, Cols, Cols> v, const S& negligible) {
  static_assert(Rows >= Cols, "one-sided Jacobi orthogonalises columns: needs rows >= cols");
  using std::sqrt;
  JacobiFactors<S, Rows, Cols> out;
  // The columns' squared norms, each computed again only when a rotation changes its column: the
  // same values as computing them for every pair, at a third of the products of a sweep. Held in
  // the storage the singular values take at the end.
  Eigen::Matrix<S, Cols, 1> sigma;
  for (int k = 0; k < Cols; ++k) sigma(k) = column_squared_norm(w, k);
  for (int sweep = 0; sweep < kMaxJacobiSweeps && !out.converged; ++sweep) {
    bool rotated = false;
    for (int p = 0; p < Cols - 1; ++p) {
      for (int q = p + 1; q < Cols; ++q) {
        const S alpha = sigma(p);
        const S beta = sigma(q);
        const S gamma = column_dot(w, p, w, q);
        if (!(alpha > negligible && beta > negligible)) continue;
        // Orthogonal to working precision. The tolerance is Rows·ε (LAPACK's dgesvj uses
        // sqrt(Rows)·ε): a rotation leaves a residue of a few ε in the cosine, and a bound of one ε
        // keeps re-rotating it for ever when singular values are close (seen on a real L near
        // convergence, where four of them are within 2e-1 of 1; jacobi_svd_test).
        if (orthogonal_to_working_precision<Rows>(alpha, beta, gamma)) continue;
        rotated = true;
        if constexpr (std::numeric_limits<S>::is_exact) {
          const FineRotation rotation = fine_jacobi_rotation(alpha, beta, gamma, jacobi_rotation<S>);
          rotate_columns_fine(w, p, q, rotation);
          rotate_columns_fine(v, p, q, rotation);
        } else {
          const PlaneRotation<S> rotation = jacobi_rotation(alpha, beta, gamma);
          rotate_columns(w, p, q, rotation.c, rotation.s);
          rotate_columns(v, p, q, rotation.c, rotation.s);
        }
        sigma(p) = column_squared_norm(w, p);
        sigma(q) = column_squared_norm(w, q);
      }
    }
    out.sweeps = sweep + 1;
    out.converged = !rotated;
  }

  // Column norms are the singular values; order them by selection sort (Cols is tiny).
  for (int k = 0; k < Cols; ++k) sigma(k) = sqrt(sigma(k));
  for (int k = 0; k < Cols; ++k) {
    int largest = k;
    for (int j = k + 1; j < Cols; ++j) {
      if (sigma(j) > sigma(largest)) largest = j;
    }
    if (largest != k) {
      std::swap(sigma(k), sigma(largest));
      w.col(k).swap(w.col(largest));
      v.col(k).swap(v.col(largest));
    }
  }
  out.w = w;
  out.sigma = sigma;
  out.v = v;
  return out;
}

// The squared column norm at or below which the sweeps take a column for zero: columns whose norm
// has fallen below ε·‖A‖ are zero to working precision, and rotating them against others only stirs
// rounding noise (and would never stop). In an exact type ε² is below half an ulp, so the bound
// ε² ‖A‖² is 0, as the scalar's own products would round it, without forming ‖A‖².
template <typename S, int Rows, int Cols>
S negligible_squared_norm(const Eigen::Matrix<S, Rows, Cols>& a) {
  if constexpr (std::numeric_limits<S>::is_exact) {
    static_assert(S::kFractionBits > 1, "ε² = 2^−2F rounds to zero at 2^−F");
    return S(0);
  } else {
    const S eps = Eigen::NumTraits<S>::epsilon();
    return eps * eps * a.squaredNorm();
  }
}

// U = W diag(σ)⁻¹, zero columns for σ = 0.
template <typename S, int Rows, int Cols>
SvdResult<S, Rows, Cols> with_left_singular_vectors(const JacobiFactors<S, Rows, Cols>& factors) {
  SvdResult<S, Rows, Cols> out;
  for (int k = 0; k < Cols; ++k) {
    if (factors.sigma(k) > S(0)) {
      divide_column(out.u, k, factors.w, factors.sigma(k));
    } else {
      out.u.col(k).setZero();
    }
  }
  out.sigma = factors.sigma;
  out.v = factors.v;
  out.sweeps = factors.sweeps;
  out.converged = factors.converged;
  return out;
}

// Modified Gram–Schmidt on the columns of m, in place; false (m unusable) when a column is not
// independent of the ones before it to within √ε of its norm. In fixed point each column is scaled
// by its norm's reciprocal: one division a column rather than one an entry (a column of a start
// that is orthonormal already has a norm near 1, its reciprocal as well resolved as the norm).
template <typename S, int N>
bool orthonormalise_columns(Eigen::Matrix<S, N, N>& m) {
  using std::sqrt;
  const S floor = Eigen::NumTraits<S>::epsilon();
  for (int k = 0; k < N; ++k) {
    const S original = column_squared_norm(m, k);
    for (int j = 0; j < k; ++j) subtract_scaled_column(m, k, column_dot(m, j, m, k), j);
    const S remaining = column_squared_norm(m, k);
    if (!(original > S(0)) || !(remaining > floor * original)) return false;
    if constexpr (std::numeric_limits<S>::is_exact) {
      scale_column(m, k, S(1) / sqrt(remaining));
    } else {
      divide_column(m, k, m, sqrt(remaining));
    }
  }
  return true;
}

}  // namespace detail

template <typename S, int Rows, int Cols>
JacobiFactors<S, Rows, Cols> jacobi_factors(const Eigen::Matrix<S, Rows, Cols>& a) {
  return detail::jacobi_sweeps<S, Rows, Cols>(a, Eigen::Matrix<S, Cols, Cols>::Identity(),
                                              detail::negligible_squared_norm(a));
}

template <typename S, int Rows, int Cols>
SvdResult<S, Rows, Cols> jacobi_svd(const Eigen::Matrix<S, Rows, Cols>& a) {
  return detail::with_left_singular_vectors(jacobi_factors(a));
}

// The sweeps from a start taken as it is, without Gram–Schmidt: for a V carried from the last
// decomposition, orthonormal but for the rounding of the rotations it has taken since it last was.
// The sweeps keep W = A V for any invertible V, and then A⁺ = (AᵀA)⁻¹Aᵀ = V (WᵀW)⁻¹ Wᵀ = V Σ⁻² Wᵀ
// once W's columns are orthogonal: L̂⁺ e through the factors does not see V's drift. The singular
// values σ_k = ‖A v_k‖ see it to first order, relatively by at most the columns' departure from
// orthonormality, which the caller bounds by orthonormalising the start every few steps
// (control_law.hpp: the law's warm start).
template <typename S, int Rows, int Cols>
JacobiFactors<S, Rows, Cols> jacobi_factors_carried(const Eigen::Matrix<S, Rows, Cols>& a,
                                                    const Eigen::Matrix<S, Cols, Cols>& carried) {
  return detail::jacobi_sweeps<S, Rows, Cols>(matrix_product(a, carried), carried, detail::negligible_squared_norm(a));
}

// The same decomposition started from a guess of V, e.g. the previous control step's for an L̂
// that changes little between steps: W = A V₀ is then nearly orthogonal already, and the sweeps
// fall from five to seven to about four in floating point (the last one a sweep without rotation
// at ε) and to about two in fixed point (jacobi_svd_test, fixed_core_test). The guess is first made
// orthonormal (Gram–Schmidt), so that rounding carried from step to step never accumulates in V;
// a guess of lower rank falls back to the identity. Same result as jacobi_svd(a) to the rounding of
// the rotations, and the same sweep limit.
template <typename S, int Rows, int Cols>
JacobiFactors<S, Rows, Cols> jacobi_factors(const Eigen::Matrix<S, Rows, Cols>& a, Eigen::Matrix<S, Cols, Cols> start) {
  if (!all_finite(start) || !detail::orthonormalise_columns(start)) return jacobi_factors(a);
  return jacobi_factors_carried(a, start);
}

template <typename S, int Rows, int Cols>
SvdResult<S, Rows, Cols> jacobi_svd(const Eigen::Matrix<S, Rows, Cols>& a, const Eigen::Matrix<S, Cols, Cols>& start) {
  return detail::with_left_singular_vectors(jacobi_factors(a, start));
}

}  // namespace vservo
