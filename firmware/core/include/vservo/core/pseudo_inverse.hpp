// Moore–Penrose pseudo-inverse A⁺ = V diag(1/σ_k) Uᵀ, keeping the singular values above a
// relative tolerance (the others count as zero: the rank). Reports the condition number
// σ_max/σ_min of A over all its singular values, which the supervisor uses to refuse a
// near-singular interaction matrix rather than command huge velocities.
#pragma once

#include <algorithm>

#include <limits>

#include <Eigen/Core>

#include "vservo/core/column_kernels.hpp"
#include "vservo/core/jacobi_svd.hpp"

namespace vservo {

template <typename S, int Rows, int Cols>
struct PseudoInverse {
  Eigen::Matrix<S, Cols, Rows> matrix = Eigen::Matrix<S, Cols, Rows>::Zero();
  int rank = 0;
  S condition_number = std::numeric_limits<S>::infinity();
  bool converged = false;
};

// Default tolerance: singular values below max(rows, cols) · ε · σ_max are zero (as in LAPACK's
// and NumPy's pinv).
template <typename S, int Rows, int Cols>
S default_pseudo_inverse_tolerance() {
  return S(std::max(Rows, Cols)) * Eigen::NumTraits<S>::epsilon();
}

// The pseudo-inverse from A's decomposition.
template <typename S, int Rows, int Cols>
PseudoInverse<S, Rows, Cols> pseudo_inverse_of(const SvdResult<S, Rows, Cols>& svd,
                                               S relative_tolerance = default_pseudo_inverse_tolerance<S, Rows, Cols>()) {
  PseudoInverse<S, Rows, Cols> out;
  out.converged = svd.converged;
  const S largest = svd.sigma(0);
  const S smallest = svd.sigma(Cols - 1);
  if (smallest > S(0)) out.condition_number = largest / smallest;
  for (int k = 0; k < Cols; ++k) {
    if (!(svd.sigma(k) > relative_tolerance * largest)) break;  // descending: the rest are smaller
    add_scaled_outer_product(out.matrix, svd.v, svd.u, k, svd.sigma(k));
    ++out.rank;
  }
  return out;
}

template <typename S, int Rows, int Cols>
PseudoInverse<S, Rows, Cols> pseudo_inverse(const Eigen::Matrix<S, Rows, Cols>& a,
                                            S relative_tolerance = default_pseudo_inverse_tolerance<S, Rows, Cols>()) {
  return pseudo_inverse_of(jacobi_svd(a), relative_tolerance);
}

}  // namespace vservo
