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

// σ_max/σ_min of descending singular values, infinite (the scalar's largest) when σ_min = 0.
template <typename S, int Cols>
S condition_number(const Eigen::Matrix<S, Cols, 1>& sigma) {
  const S smallest = sigma(Cols - 1);
  return smallest > S(0) ? sigma(0) / smallest : std::numeric_limits<S>::infinity();
}

// The number of descending singular values above relative_tolerance · σ_max.
template <typename S, int Cols>
int numerical_rank(const Eigen::Matrix<S, Cols, 1>& sigma, const S& relative_tolerance) {
  const S threshold = relative_tolerance * sigma(0);
  int rank = 0;
  while (rank < Cols && sigma(rank) > threshold) ++rank;
  return rank;
}

// The pseudo-inverse from A's decomposition.
template <typename S, int Rows, int Cols>
PseudoInverse<S, Rows, Cols> pseudo_inverse_of(const SvdResult<S, Rows, Cols>& svd,
                                               S relative_tolerance = default_pseudo_inverse_tolerance<S, Rows, Cols>()) {
  PseudoInverse<S, Rows, Cols> out;
  out.converged = svd.converged;
  out.condition_number = condition_number(svd.sigma);
  out.rank = numerical_rank(svd.sigma, relative_tolerance);
  for (int k = 0; k < out.rank; ++k) add_scaled_outer_product(out.matrix, svd.v, svd.u, k, svd.sigma(k));
  return out;
}

template <typename S, int Rows, int Cols>
PseudoInverse<S, Rows, Cols> pseudo_inverse(const Eigen::Matrix<S, Rows, Cols>& a,
                                            S relative_tolerance = default_pseudo_inverse_tolerance<S, Rows, Cols>()) {
  return pseudo_inverse_of(jacobi_svd(a), relative_tolerance);
}

}  // namespace vservo
