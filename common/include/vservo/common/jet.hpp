// Forward-mode automatic differentiation: a value together with its derivatives with respect to N
// parameters, propagated exactly by the chain rule through every arithmetic operation.
//
// vservo uses it with N = 6, the camera velocity: seeding each raw moment with its interaction
// row L_mij (Chaumette 2004) and evaluating a feature f(m) on Jets yields f and
// L_f = Σ ∂f/∂m_ij · L_mij in one pass, with no hand-derived (and error-prone) partial derivatives.
// Fixed size, no heap: safe in the firmware.
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <type_traits>
#include <utility>

#include <Eigen/Core>

#include "vservo/common/kernel.hpp"

namespace vservo {

template <typename S, int N>
struct Jet {
  using Gradient = Eigen::Matrix<S, N, 1>;
  S a;         // value
  Gradient v;  // ∂value/∂parameter_k

  // The constant 0 (a zero gradient).
  Jet() : a(S(0)) { zero_gradient(); }
  template <typename A, typename = std::enable_if_t<std::is_arithmetic_v<A>>>
  explicit Jet(A value) : a(static_cast<S>(value)) {
    zero_gradient();
  }
  Jet(S value, const Gradient& gradient) : a(value), v(gradient) {}

  // The value, and a gradient its caller sets, coefficient by coefficient, before reading any: for
  // the kernels below, which would otherwise store every derivative twice.
  struct GradientToBeSet {};
  Jet(S value, GradientToBeSet /*tag*/) : a(value) {}

 private:
  // Coefficient by coefficient, unrolled: at -Os Eigen's setZero is an out-of-line call to memset
  // for the few bytes of a gradient, several times the cost of its stores.
  template <std::size_t... K>
  [[gnu::always_inline]] void zero_coefficients(std::index_sequence<K...> /*indices*/) {
    ((v.coeffRef(static_cast<Eigen::Index>(K)) = S(0)), ...);
  }
  [[gnu::always_inline]] void zero_gradient() {
    zero_coefficients(std::make_index_sequence<static_cast<std::size_t>(N)>());
  }

 public:
  EIGEN_MAKE_ALIGNED_OPERATOR_NEW
};

template <typename T>
struct IsJet : std::false_type {};
template <typename S, int N>
struct IsJet<Jet<S, N>> : std::true_type {};

// The type a constant factor of a T is best held in: the scalar S for a Jet<S, N>, whose product
// by a Jet is N + 1 scalar products (a constant Jet's would be 2N + 1, half of them by its zero
// gradient, for the same value and derivatives), T itself for any other type.
template <typename T>
struct ConstantFactor {
  using type = T;
};
template <typename S, int N>
struct ConstantFactor<Jet<S, N>> {
  using type = S;
};
template <typename T>
using ConstantFactorOf = typename ConstantFactor<T>::type;

// The value part, whatever the type: lets generic code branch on values (α disambiguation) without
// the branch itself being differentiated.
template <typename S, typename = std::enable_if_t<std::is_arithmetic_v<S>>>
constexpr S value_of(S x) { return x; }
template <typename S, int N>
S value_of(const Jet<S, N>& x) { return x.a; }

namespace detail {

// The operations made of products and sums, for an exact (fixed-point) scalar, as loops over the N
// derivatives (kernel.hpp): at -Os each would otherwise be 2N + 1 calls of the scalar's operators
// and a call per coefficient of the vector expression. Each derivative is the expression the
// vector form computes for that coefficient, of the same operands: the same result, bit for bit.
// Floating-point scalars keep the vector expressions, which their compilers inline and vectorise.
template <typename S>
inline constexpr bool kJetKernels = std::numeric_limits<S>::is_exact;

template <typename S, int N>
Jet<S, N> jet_with_value(const S& value) {
  return Jet<S, N>(value, typename Jet<S, N>::GradientToBeSet{});
}

template <typename S, int N>
VSERVO_KERNEL Jet<S, N> jet_sum(const Jet<S, N>& x, const Jet<S, N>& y) {
  Jet<S, N> out = jet_with_value<S, N>(x.a + y.a);
  for (int k = 0; k < N; ++k) out.v[k] = x.v[k] + y.v[k];
  return out;
}
template <typename S, int N>
VSERVO_KERNEL Jet<S, N> jet_difference(const Jet<S, N>& x, const Jet<S, N>& y) {
  Jet<S, N> out = jet_with_value<S, N>(x.a - y.a);
  for (int k = 0; k < N; ++k) out.v[k] = x.v[k] - y.v[k];
  return out;
}
// d(xy) = y dx + x dy
template <typename S, int N>
VSERVO_KERNEL Jet<S, N> jet_product(const Jet<S, N>& x, const Jet<S, N>& y) {
  Jet<S, N> out = jet_with_value<S, N>(x.a * y.a);
  for (int k = 0; k < N; ++k) out.v[k] = y.a * x.v[k] + x.a * y.v[k];
  return out;
}
template <typename S, int N>
VSERVO_KERNEL Jet<S, N> jet_scaled(const S& x, const Jet<S, N>& y) {
  Jet<S, N> out = jet_with_value<S, N>(x * y.a);
  for (int k = 0; k < N; ++k) out.v[k] = x * y.v[k];
  return out;
}
template <typename S, int N>
VSERVO_KERNEL Jet<S, N> jet_scaled(const Jet<S, N>& x, const S& y) {
  Jet<S, N> out = jet_with_value<S, N>(x.a * y);
  for (int k = 0; k < N; ++k) out.v[k] = x.v[k] * y;
  return out;
}

}  // namespace detail

template <typename S, int N>
Jet<S, N> operator-(const Jet<S, N>& x) { return {-x.a, -x.v}; }
template <typename S, int N>
Jet<S, N> operator+(const Jet<S, N>& x, const Jet<S, N>& y) {
  if constexpr (detail::kJetKernels<S>) return detail::jet_sum(x, y);
  else return {x.a + y.a, x.v + y.v};
}
template <typename S, int N>
Jet<S, N> operator-(const Jet<S, N>& x, const Jet<S, N>& y) {
  if constexpr (detail::kJetKernels<S>) return detail::jet_difference(x, y);
  else return {x.a - y.a, x.v - y.v};
}
template <typename S, int N>
Jet<S, N> operator*(const Jet<S, N>& x, const Jet<S, N>& y) {
  if constexpr (detail::kJetKernels<S>) return detail::jet_product(x, y);
  else return {x.a * y.a, y.a * x.v + x.a * y.v};
}
template <typename S, int N>
Jet<S, N> operator/(const Jet<S, N>& x, const Jet<S, N>& y) {
  const S q = x.a / y.a;
  return {q, (x.v - q * y.v) / y.a};
}

template <typename S, int N>
Jet<S, N> operator+(const Jet<S, N>& x, S y) { return {x.a + y, x.v}; }
template <typename S, int N>
Jet<S, N> operator+(S x, const Jet<S, N>& y) { return {x + y.a, y.v}; }
template <typename S, int N>
Jet<S, N> operator-(const Jet<S, N>& x, S y) { return {x.a - y, x.v}; }
template <typename S, int N>
Jet<S, N> operator-(S x, const Jet<S, N>& y) { return {x - y.a, -y.v}; }
template <typename S, int N>
Jet<S, N> operator*(const Jet<S, N>& x, S y) {
  if constexpr (detail::kJetKernels<S>) return detail::jet_scaled(x, y);
  else return {x.a * y, x.v * y};
}
template <typename S, int N>
Jet<S, N> operator*(S x, const Jet<S, N>& y) {
  if constexpr (detail::kJetKernels<S>) return detail::jet_scaled(x, y);
  else return {x * y.a, x * y.v};
}
template <typename S, int N>
Jet<S, N> operator/(const Jet<S, N>& x, S y) { return {x.a / y, x.v / y}; }
template <typename S, int N>
Jet<S, N> operator/(S x, const Jet<S, N>& y) {
  const S q = x / y.a;
  return {q, (-q / y.a) * y.v};
}

template <typename S, int N>
Jet<S, N>& operator+=(Jet<S, N>& x, const Jet<S, N>& y) { return x = x + y; }
template <typename S, int N>
Jet<S, N>& operator-=(Jet<S, N>& x, const Jet<S, N>& y) { return x = x - y; }
template <typename S, int N>
Jet<S, N>& operator*=(Jet<S, N>& x, const Jet<S, N>& y) { return x = x * y; }

template <typename S, int N>
bool operator<(const Jet<S, N>& x, const Jet<S, N>& y) { return x.a < y.a; }
template <typename S, int N>
bool operator>(const Jet<S, N>& x, const Jet<S, N>& y) { return x.a > y.a; }

// d sqrt(x) = dx / (2 sqrt(x)); undefined at 0, like the feature it would belong to.
template <typename S, int N>
Jet<S, N> sqrt(const Jet<S, N>& x) {
  using std::sqrt;
  const S r = sqrt(x.a);
  return {r, x.v / (S(2) * r)};
}
template <typename S, int N>
Jet<S, N> sin(const Jet<S, N>& x) {
  using std::cos;
  using std::sin;
  return {sin(x.a), cos(x.a) * x.v};
}
template <typename S, int N>
Jet<S, N> cos(const Jet<S, N>& x) {
  using std::cos;
  using std::sin;
  return {cos(x.a), -sin(x.a) * x.v};
}
// d atan2(y, x) = (x dy − y dx) / (x² + y²)
template <typename S, int N>
Jet<S, N> atan2(const Jet<S, N>& y, const Jet<S, N>& x) {
  using std::atan2;
  const S r2 = x.a * x.a + y.a * y.a;
  return {atan2(y.a, x.a), (x.a * y.v - y.a * x.v) / r2};
}

}  // namespace vservo
