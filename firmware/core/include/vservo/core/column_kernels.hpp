// The loops of the SVD, the pseudo-inverse and the control law over the columns of small
// fixed-size matrices. For an exact (fixed-point) scalar they are kernels (kernel.hpp): at -Os each
// operation of an Eigen expression on Fixed would be a call, and each coefficient another. A
// floating-point scalar keeps the Eigen expressions, which its compiler inlines and vectorises.
//
// The exact scalar's kernels give the Eigen expressions' results:
//  - a coefficient-wise kernel (a rotation, an axpy, a division, an outer product) computes each
//    coefficient by the expression Eigen computes for it;
//  - a reduction (a dot product, a matrix product) rounds each product as the scalar's operator*
//    does and adds them exactly in 64 bits, the range checked once, on the sum: Eigen's sum of the
//    scalar's products, exact in any order, whenever none of its products and partial sums leaves
//    the range. Where one did, Eigen's counted a saturation, which refuses the step; this one counts
//    it only if the sum itself is out of range, and is otherwise exact.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>

#include <Eigen/Core>

#include "vservo/common/kernel.hpp"
#include "vservo/fixed/fixed_point.hpp"

namespace vservo {

template <typename S>
inline constexpr bool kColumnKernels = std::numeric_limits<S>::is_exact;

namespace detail {

// The product of two fixed-point raws, rounded as the scalar's operator* rounds it but not yet
// range-checked: below 2^(62 − F) in magnitude, so that six of them sum within 63 bits.
template <typename S>
std::int64_t rounded_raw_product(const S& a, const S& b) {
  static_assert(S::kFractionBits >= 4, "six rounded products must sum within 63 bits");
  return fixed::detail::round_shift_product(std::int64_t{a.raw()} * std::int64_t{b.raw()}, S::kFractionBits);
}

template <typename S, int Rows, int ColsA, int ColsB>
VSERVO_KERNEL S column_dot_kernel(const Eigen::Matrix<S, Rows, ColsA>& a, int p, const Eigen::Matrix<S, Rows, ColsB>& b,
                           int q) {
  static_assert(Rows <= 6, "the 64-bit sum holds six rounded products");
  std::int64_t sum = 0;
  for (int r = 0; r < Rows; ++r) sum += rounded_raw_product(a(r, p), b(r, q));
  return S::from_raw(sum);
}

template <typename S, int Rows, int Inner, int Cols>
VSERVO_KERNEL S row_column_dot_kernel(const Eigen::Matrix<S, Rows, Inner>& a, int i, const Eigen::Matrix<S, Inner, Cols>& b,
                               int j) {
  static_assert(Inner <= 6, "the 64-bit sum holds six rounded products");
  std::int64_t sum = 0;
  for (int k = 0; k < Inner; ++k) sum += rounded_raw_product(a(i, k), b(k, j));
  return S::from_raw(sum);
}

template <typename S, int Rows, int Cols>
VSERVO_KERNEL void rotate_columns_kernel(Eigen::Matrix<S, Rows, Cols>& m, int p, int q, const S& c, const S& s) {
  for (int r = 0; r < Rows; ++r) {
    const S mp = m(r, p);
    const S mq = m(r, q);
    m(r, p) = c * mp - s * mq;
    m(r, q) = s * mp + c * mq;
  }
}

template <typename S, int Rows, int Cols>
VSERVO_KERNEL void subtract_scaled_column_kernel(Eigen::Matrix<S, Rows, Cols>& m, int k, const S& factor, int j) {
  for (int r = 0; r < Rows; ++r) m(r, k) -= factor * m(r, j);
}

template <typename S, int Rows, int Cols>
VSERVO_KERNEL void scale_column_kernel(Eigen::Matrix<S, Rows, Cols>& m, int k, const S& factor) {
  for (int r = 0; r < Rows; ++r) m(r, k) *= factor;
}

// The division is a call in any case, and costs many times its call: a plain loop.
template <typename S, int Rows, int Cols>
void divide_column_loop(Eigen::Matrix<S, Rows, Cols>& out, int k, const Eigen::Matrix<S, Rows, Cols>& m, const S& d) {
  for (int r = 0; r < Rows; ++r) out(r, k) = m(r, k) / d;
}

template <typename S, int Rows, int Cols>
VSERVO_KERNEL void add_scaled_outer_product_kernel(Eigen::Matrix<S, Cols, Rows>& out, const Eigen::Matrix<S, Cols, Cols>& v,
                                            const Eigen::Matrix<S, Rows, Cols>& u, int k, const S& d) {
  Eigen::Matrix<S, Cols, 1> scaled;
  for (int i = 0; i < Cols; ++i) scaled(i) = v(i, k) / d;
  for (int j = 0; j < Rows; ++j) {
    for (int i = 0; i < Cols; ++i) out(i, j) += scaled(i) * u(j, k);
  }
}

}  // namespace detail

// Σ_r a(r, p) · b(r, q).
template <typename S, int Rows, int ColsA, int ColsB>
S column_dot(const Eigen::Matrix<S, Rows, ColsA>& a, int p, const Eigen::Matrix<S, Rows, ColsB>& b, int q) {
  if constexpr (kColumnKernels<S>)
    return detail::column_dot_kernel(a, p, b, q);
  else
    return a.col(p).dot(b.col(q));
}

template <typename S, int Rows, int Cols>
S column_squared_norm(const Eigen::Matrix<S, Rows, Cols>& a, int p) {
  if constexpr (kColumnKernels<S>)
    return detail::column_dot_kernel(a, p, a, p);
  else
    return a.col(p).squaredNorm();
}

template <typename S, int Rows, int Cols>
S column_norm(const Eigen::Matrix<S, Rows, Cols>& a, int p) {
  using std::sqrt;
  if constexpr (kColumnKernels<S>) return sqrt(detail::column_dot_kernel(a, p, a, p));
  else return a.col(p).norm();
}

// (p, q) ← (c p − s q, s p + c q): a plane rotation of two columns.
template <typename S, int Rows, int Cols>
void rotate_columns(Eigen::Matrix<S, Rows, Cols>& m, int p, int q, const S& c, const S& s) {
  // The same loop for every scalar: in floating point the kernel has nothing to inline.
  detail::rotate_columns_kernel(m, p, q, c, s);
}

// column k ← column k − factor · column j.
template <typename S, int Rows, int Cols>
void subtract_scaled_column(Eigen::Matrix<S, Rows, Cols>& m, int k, const S& factor, int j) {
  if constexpr (kColumnKernels<S>)
    detail::subtract_scaled_column_kernel(m, k, factor, j);
  else
    m.col(k) -= factor * m.col(j);
}

// column k ← factor · column k.
template <typename S, int Rows, int Cols>
void scale_column(Eigen::Matrix<S, Rows, Cols>& m, int k, const S& factor) {
  if constexpr (kColumnKernels<S>)
    detail::scale_column_kernel(m, k, factor);
  else
    m.col(k) *= factor;
}

// column k of out ← column k of m / d (out may be m).
template <typename S, int Rows, int Cols>
void divide_column(Eigen::Matrix<S, Rows, Cols>& out, int k, const Eigen::Matrix<S, Rows, Cols>& m, const S& d) {
  if constexpr (kColumnKernels<S>)
    detail::divide_column_loop(out, k, m, d);
  else
    out.col(k) = m.col(k) / d;
}

// out += (v column k / d) · (u column k)ᵀ: one term of V diag(1/σ) Uᵀ.
template <typename S, int Rows, int Cols>
void add_scaled_outer_product(Eigen::Matrix<S, Cols, Rows>& out, const Eigen::Matrix<S, Cols, Cols>& v,
                              const Eigen::Matrix<S, Rows, Cols>& u, int k, const S& d) {
  if constexpr (kColumnKernels<S>)
    detail::add_scaled_outer_product_kernel(out, v, u, k, d);
  else
    out += (v.col(k) / d) * u.col(k).transpose();
}

// a · b.
template <typename S, int Rows, int Inner, int Cols>
Eigen::Matrix<S, Rows, Cols> matrix_product(const Eigen::Matrix<S, Rows, Inner>& a, const Eigen::Matrix<S, Inner, Cols>& b) {
  if constexpr (kColumnKernels<S>) {
    Eigen::Matrix<S, Rows, Cols> out;
    for (int j = 0; j < Cols; ++j) {
      for (int i = 0; i < Rows; ++i) out(i, j) = detail::row_column_dot_kernel(a, i, b, j);
    }
    return out;
  } else {
    return a * b;
  }
}

// α · (a · x), as Eigen evaluates it: its product of a scalar and a matrix product scales the
// matrix, Σ_k (α a(i, k)) · x(k), one rounding per scaled coefficient and per term; the exact
// scalar's loop does the same.
template <typename S, int Rows, int Inner>
Eigen::Matrix<S, Rows, 1> scaled_matrix_product(const S& alpha, const Eigen::Matrix<S, Rows, Inner>& a,
                                         const Eigen::Matrix<S, Inner, 1>& x) {
  if constexpr (kColumnKernels<S>) {
    const Eigen::Matrix<S, Rows, Inner> scaled = alpha * a;
    return matrix_product(scaled, x);
  } else {
    return alpha * (a * x);
  }
}

}  // namespace vservo
