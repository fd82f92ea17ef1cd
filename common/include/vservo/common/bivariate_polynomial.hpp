// Polynomials in (x, y) of total degree <= 6, stored like a moment set: the coefficient of x^i y^j
// at moment_index(i, j). Their integral over a region is Σ c_ij m_ij, which is how the moments of a
// warped region are written in terms of the region's own moments (warped_moments.hpp). Generic in
// the value type, so that Jets carry derivatives through. Fixed size, no heap.
#pragma once

#include <array>
#include <cstddef>

#include "vservo/common/moment_set.hpp"

namespace vservo {

inline constexpr int kPolynomialTerms = (kMaxMomentOrder + 1) * (kMaxMomentOrder + 2) / 2;

template <typename T>
struct BivariatePolynomial {
  std::array<T, kPolynomialTerms> c{};
  int degree = 0;

  static BivariatePolynomial constant(const T& value) {
    BivariatePolynomial p = zero();
    p.c[0] = value;
    return p;
  }
  // a x + b y + c0
  static BivariatePolynomial linear(const T& a, const T& b, const T& c0) {
    BivariatePolynomial p = zero();
    p.c[static_cast<std::size_t>(moment_index(0, 0))] = c0;
    p.c[static_cast<std::size_t>(moment_index(1, 0))] = a;
    p.c[static_cast<std::size_t>(moment_index(0, 1))] = b;
    p.degree = 1;
    return p;
  }
  static BivariatePolynomial zero() {
    BivariatePolynomial p;
    p.c.fill(T(0));
    return p;
  }
};

// The product, with the terms of degree above 6 dropped (the caller keeps the degree in range
// where it needs the product exact).
template <typename T>
BivariatePolynomial<T> operator*(const BivariatePolynomial<T>& p, const BivariatePolynomial<T>& q) {
  BivariatePolynomial<T> r = BivariatePolynomial<T>::zero();
  r.degree = p.degree + q.degree < kMaxMomentOrder ? p.degree + q.degree : kMaxMomentOrder;
  for_each_moment(p.degree, [&](int i, int j, int ip) {
    for_each_moment(q.degree, [&](int k, int l, int iq) {
      if (i + j + k + l > kMaxMomentOrder) return;
      r.c[static_cast<std::size_t>(moment_index(i + k, j + l))] +=
          p.c[static_cast<std::size_t>(ip)] * q.c[static_cast<std::size_t>(iq)];
    });
  });
  return r;
}

// p ← p · (a x + b y + c0) in place, the terms of degree above 6 dropped: each new coefficient
// c'_ij = c0 c_ij + a c_(i−1)j + b c_i(j−1) reads only its own and lower degrees, so going from the
// highest degree down needs no copy (the stack of a Jet-valued polynomial is what this saves).
template <typename T>
void multiply_by_linear(BivariatePolynomial<T>& p, const T& a, const T& b, const T& c0) {
  const int degree = p.degree < kMaxMomentOrder ? p.degree + 1 : kMaxMomentOrder;
  for (int n = degree; n >= 0; --n) {
    for (int j = 0; j <= n; ++j) {
      const int i = n - j;
      T value = n <= p.degree ? c0 * p.c[static_cast<std::size_t>(moment_index(i, j))] : T(0);
      if (i > 0) value += a * p.c[static_cast<std::size_t>(moment_index(i - 1, j))];
      if (j > 0) value += b * p.c[static_cast<std::size_t>(moment_index(i, j - 1))];
      p.c[static_cast<std::size_t>(moment_index(i, j))] = value;
    }
  }
  p.degree = degree;
}

// ∫ p over the region whose moments are m (or Σ over the points of a point set): Σ c_ij m_ij.
template <typename T, typename S>
T integral(const BivariatePolynomial<T>& p, const MomentSet<S>& m) {
  T sum = T(0);
  for_each_moment(p.degree, [&](int i, int j, int index) {
    sum += p.c[static_cast<std::size_t>(index)] * m(i, j);
  });
  return sum;
}

}  // namespace vservo
