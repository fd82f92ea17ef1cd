// The centred moments of a moment array whose centroid is already the origin in value — the wire's
// normalised moments (normalised_moments.hpp), ν10 = ν01 = 0 — carried on Jets for their rows.
//
// The binomial expansion μ_ij = Σ C(i,k) C(j,l) (−x̄)^(i−k) (−ȳ)^(j−l) m_kl (centred_moments.hpp)
// then keeps three terms: with x̄ = 0 in value every power (−x̄)^n, n ≥ 2, is 0 in value and in
// derivative (d x̄ⁿ = n x̄ⁿ⁻¹ dx̄), and so is (−x̄)(−ȳ):
//
//   μ_ij = m_ij + i (−x̄) m_(i−1,j) + j (−ȳ) m_(i,j−1)      (values m_ij, rows first order in dx̄, dȳ)
//
// For an exact (fixed-point) scalar the values are the expansion's, bit for bit (the surviving
// products of values are 0 · m). Each row entry is the three terms' exact sum rounded once
// (product_sum.hpp): dm_ij + i m_(i−1,j) d(−x̄) + j m_(i,j−1) d(−ȳ), with d(−x̄) = −dm10 / m00 (m10 = 0
// in value, and m00 = 1 for the wire's moments, whose division is then skipped). The expansion
// rounds each of its two products: this is within ½ ulp of the exact rows, the expansion within
// 1½. It skips 118 of the 126 Jet terms of order ≤ 5 and the products of the zero values. Floating
// point rounds its sums and keeps the expansion; so does any array whose centroid is not exactly
// the origin.
#pragma once

#include <array>
#include <cstdint>
#include <limits>

#include "vservo/common/centred_moments.hpp"
#include "vservo/common/jet.hpp"
#include "vservo/common/kernel.hpp"
#include "vservo/fixed/product_sum.hpp"

namespace vservo {

namespace detail {

// −dm10 / m00: the derivative of −m10 / m00 at m10 = 0 in value.
template <typename S, int N>
Eigen::Matrix<S, N, 1> minus_centroid_gradient(const Jet<S, N>& first_moment, const S& m00) {
  if (m00 == S(1)) return -first_moment.v;
  return -(first_moment.v / m00);
}

// The row of μ_ij = m_ij + i (−x̄) m_(i−1,j) + j (−ȳ) m_(i,j−1) for −x̄, −ȳ zero in value, one
// rounding an entry.
template <typename S, int N>
VSERVO_KERNEL Eigen::Matrix<S, N, 1> centred_row(const Jet<S, N>& m, const S& x_weight,
                                                 const Eigen::Matrix<S, N, 1>& dx, const S& y_weight,
                                                 const Eigen::Matrix<S, N, 1>& dy) {
  Eigen::Matrix<S, N, 1> row;
  for (int k = 0; k < N; ++k) {
    fixed::ProductSum<S> sum;
    sum.add(m.v[k]);
    sum.add(x_weight, dx[k]);
    sum.add(y_weight, dy[k]);
    row[k] = sum.value();
  }
  return row;
}

}  // namespace detail

template <typename T>
MomentArray<T> centred_moments_at_origin(const MomentArray<T>& m, int order) {
  using S = decltype(value_of(m[0]));
  if constexpr (!std::numeric_limits<S>::is_exact) {
    return centred_moments(m, order);
  } else {
    const T& m10 = m[moment_index(1, 0)];
    const T& m01 = m[moment_index(0, 1)];
    if (!(value_of(m10) == S(0)) || !(value_of(m01) == S(0)) || !(value_of(m[0]) > S(0))) {
      return centred_moments(m, order);
    }
    MomentArray<T> centred{};
    if constexpr (IsJet<T>::value) {
      using Gradient = typename T::Gradient;
      const Gradient dx = detail::minus_centroid_gradient(m10, m[0].a);
      const Gradient dy = detail::minus_centroid_gradient(m01, m[0].a);
      for_each_moment(order, [&](int i, int j, int index) {
        const T& moment = m[static_cast<std::size_t>(index)];
        const S x_weight = i > 0 ? integer_multiple(i, m[static_cast<std::size_t>(moment_index(i - 1, j))].a) : S(0);
        const S y_weight = j > 0 ? integer_multiple(j, m[static_cast<std::size_t>(moment_index(i, j - 1))].a) : S(0);
        T& out = centred[static_cast<std::size_t>(index)];
        out.a = moment.a;
        out.v = detail::centred_row(moment, x_weight, dx, y_weight, dy);
      });
    } else {
      // Values alone (L*'s features): every correction is 0 · m.
      for_each_moment(order, [&](int /*i*/, int /*j*/, int index) {
        centred[static_cast<std::size_t>(index)] = m[static_cast<std::size_t>(index)];
      });
    }
    // Zero by definition, as in centred_moments.
    centred[moment_index(1, 0)] = T(0);
    centred[moment_index(0, 1)] = T(0);
    return centred;
  }
}

}  // namespace vservo
