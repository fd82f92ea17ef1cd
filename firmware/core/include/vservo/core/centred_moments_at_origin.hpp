// The centred moments of a moment array whose centroid is already the origin in value — the wire's
// normalised moments (normalised_moments.hpp), ν10 = ν01 = 0 — carried on Jets for their rows.
//
// The binomial expansion μ_ij = Σ C(i,k) C(j,l) (−x̄)^(i−k) (−ȳ)^(j−l) m_kl (centred_moments.hpp)
// then keeps three terms: with x̄ = 0 in value every power (−x̄)^n, n ≥ 2, is 0 in value and in
// derivative (d x̄ⁿ = n x̄ⁿ⁻¹ dx̄), and so is (−x̄)(−ȳ):
//
//   μ_ij = m_ij + i (−x̄) m_(i−1,j) + j (−ȳ) m_(i,j−1)      (values m_ij, rows first order in dx̄, dȳ)
//
// For an exact (fixed-point) scalar this is the expansion's result bit for bit: each surviving
// term is formed by the same products (an integer weight times −x̄, then times m_kl), the dropped
// ones are exact zeros, and fixed-point addition is exact, so the order of the sum does not matter
// (short of a partial sum beyond the range, which is counted and refused either way).
// It skips 118 of the 126 Jet terms of order ≤ 5, and of the eight left, the products of the zero
// values (detail::add_product_with_zero_valued). Floating point rounds its sums and keeps the
// expansion; so does any array whose centroid is not exactly the origin.
#pragma once

#include <array>
#include <limits>

#include "vservo/common/centred_moments.hpp"
#include "vservo/common/jet.hpp"
#include "vservo/common/kernel.hpp"

namespace vservo {

namespace detail {

// sum + w · m for a w whose value is 0 (an integer weight times −x̄ or −ȳ). The product's value is
// 0 · m and its derivative m dw + 0 · dm, and in fixed point 0 · x = 0 and x + 0 = x exactly: so
// sum + m dw is sum + w · m bit for bit (saturations included), for a third of its products. On
// values alone (L*'s features) the product is 0 and the sum unchanged.
template <typename T>
VSERVO_KERNEL void add_product_with_zero_valued(T& sum, const T& w, const T& m) {
  if constexpr (IsJet<T>::value) {
    for (int k = 0; k < static_cast<int>(T::Gradient::RowsAtCompileTime); ++k) sum.v[k] += m.a * w.v[k];
  }
}

}  // namespace detail

template <typename T>
MomentArray<T> centred_moments_at_origin(const MomentArray<T>& m, int order) {
  using S = decltype(value_of(m[0]));
  const T minus_xg = -(m[moment_index(1, 0)] / m[0]);
  const T minus_yg = -(m[moment_index(0, 1)] / m[0]);
  if (!std::numeric_limits<S>::is_exact || !(value_of(minus_xg) == S(0)) || !(value_of(minus_yg) == S(0))) {
    return centred_moments(m, order);
  }
  // The weights i (−x̄) and j (−ȳ), once per order rather than once per moment.
  std::array<T, kMaxMomentOrder + 1> x_weights{};
  std::array<T, kMaxMomentOrder + 1> y_weights{};
  for (std::size_t n = 1; n < x_weights.size() && static_cast<int>(n) <= order; ++n) {
    x_weights[n] = S(static_cast<int>(n)) * minus_xg;
    y_weights[n] = S(static_cast<int>(n)) * minus_yg;
  }
  MomentArray<T> centred{};
  for_each_moment(order, [&](int i, int j, int index) {
    T sum = m[static_cast<std::size_t>(index)];
    if (i > 0) {
      detail::add_product_with_zero_valued(sum, x_weights[static_cast<std::size_t>(i)],
                                           m[static_cast<std::size_t>(moment_index(i - 1, j))]);
    }
    if (j > 0) {
      detail::add_product_with_zero_valued(sum, y_weights[static_cast<std::size_t>(j)],
                                           m[static_cast<std::size_t>(moment_index(i, j - 1))]);
    }
    centred[static_cast<std::size_t>(index)] = sum;
  });
  // Zero by definition, as in centred_moments.
  centred[moment_index(1, 0)] = T(0);
  centred[moment_index(0, 1)] = T(0);
  return centred;
}

}  // namespace vservo
