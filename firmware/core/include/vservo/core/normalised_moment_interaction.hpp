// Interaction rows of the normalised moments ν_ij = ∬ u^i v^j dA / m00 in the frame
// u = (x − xg)/r, v = (y − yg)/r of the current image (the η of the wire, normalised_moments.hpp),
// with that frame held fixed: ν̇_ij = L_νij · (v, ω).
//
// The image motion of a point of the plane 1/Z = w(x, y) = A x + B y + C (Chaumette 2004, eq. 6):
//
//   ẋ = −v_x w + x v_z w + x y ω_x − (1 + x²) ω_y + y ω_z
//   ẏ = −v_y w + y v_z w + (1 + y²) ω_x − x y ω_y − x ω_z
//
// With x = xg + r u, y = yg + r v, and w_g = w(xg, yg), u̇ = ẋ/r and v̇ = ẏ/r are polynomials of
// degree 2 in (u, v), their coefficients of 1, u, v, u², uv, v² rows over the six twist
// components (below: the degree-0 terms carry 1/r, the degree-2 ones r, the rest O(1)). The
// moments change as (Chaumette 2004, eq. 9: the derivative of the integral over a moving region;
// for a point set the sum over moving points, without the divergence term, δ = 0)
//
//   ν̇_ij = Σ_(p,q) [ i U_pq ν_(i−1+p, j+q) + j V_pq ν_(i+p, j−1+q) + δ D_pq ν_(i+p, j+q) ]
//
// where D = ∂u̇/∂u + ∂v̇/∂v is the divergence (degree 1). This is the raw-moment formula of
// moment_interaction.hpp in the centred, scaled frame: the same derivation, every term O(1) for
// any object size, and rows up to order 5 read the η of order ≤ 6.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <utility>

#include <Eigen/Core>

#include "vservo/common/jet.hpp"
#include "vservo/common/kernel.hpp"
#include "vservo/common/normalised_moments.hpp"
#include "vservo/core/flatten.hpp"
#include "vservo/core/plane.hpp"
#include "vservo/fixed/product_sum.hpp"

namespace vservo {

namespace detail {

// Exponents (p, q) of the six monomials 1, u, v, u², uv, v².
inline constexpr int kMonomialU[6] = {0, 1, 0, 2, 1, 0};
inline constexpr int kMonomialV[6] = {0, 0, 1, 0, 1, 2};

template <typename S>
using TwistRow = Eigen::Matrix<S, 6, 1>;

template <typename S>
struct ScaledMotionField {
  std::array<TwistRow<S>, 6> u;  // u̇ = Σ u[t] · monomial t
  std::array<TwistRow<S>, 6> v;  // v̇
};

// The twist components each coefficient of the field below can be non-zero in (bit k: component k
// of (v, ω)); the others are zero for every plane and frame (the test pins them to the formulas).
inline constexpr std::uint8_t kFieldSupportU[6] = {0x3D, 0x1D, 0x2D, 0x14, 0x0C, 0x00};
inline constexpr std::uint8_t kFieldSupportV[6] = {0x3E, 0x36, 0x1E, 0x00, 0x14, 0x0C};

template <typename S>
ScaledMotionField<S> scaled_motion_field(const NormalisedMoments<S>& n, const Plane<S>& plane) {
  ScaledMotionField<S> f;
  for (std::size_t t = 0; t < 6; ++t) {
    f.u[t].setZero();
    f.v[t].setZero();
  }
  const S& cx = n.xg;
  const S& cy = n.yg;
  const S& r = n.r;
  const S wg = plane.a * cx + plane.b * cy + plane.c;
  const S wg_r = wg * n.inverse_r;
  const S ar = plane.a * r;
  const S br = plane.b * r;
  // v_x: u̇ = −w/r
  f.u[0](0) = -wg_r;
  f.u[1](0) = -plane.a;
  f.u[2](0) = -plane.b;
  // v_y: v̇ = −w/r
  f.v[0](1) = -wg_r;
  f.v[1](1) = -plane.a;
  f.v[2](1) = -plane.b;
  // v_z: u̇ = x w / r, v̇ = y w / r
  f.u[0](2) = cx * wg_r;
  f.u[1](2) = cx * plane.a + wg;
  f.u[2](2) = cx * plane.b;
  f.u[3](2) = ar;
  f.u[4](2) = br;
  f.v[0](2) = cy * wg_r;
  f.v[1](2) = cy * plane.a;
  f.v[2](2) = cy * plane.b + wg;
  f.v[4](2) = ar;
  f.v[5](2) = br;
  // ω_x: u̇ = x y / r, v̇ = (1 + y²) / r
  f.u[0](3) = cx * cy * n.inverse_r;
  f.u[1](3) = cy;
  f.u[2](3) = cx;
  f.u[4](3) = r;
  f.v[0](3) = (S(1) + cy * cy) * n.inverse_r;
  f.v[2](3) = S(2) * cy;
  f.v[5](3) = r;
  // ω_y: u̇ = −(1 + x²) / r, v̇ = −x y / r
  f.u[0](4) = -((S(1) + cx * cx) * n.inverse_r);
  f.u[1](4) = S(-2) * cx;
  f.u[3](4) = -r;
  f.v[0](4) = -(cx * cy * n.inverse_r);
  f.v[1](4) = -cy;
  f.v[2](4) = -cx;
  f.v[4](4) = -r;
  // ω_z: u̇ = y / r, v̇ = −x / r
  f.u[0](5) = cy * n.inverse_r;
  f.u[2](5) = S(1);
  f.v[0](5) = -(cx * n.inverse_r);
  f.v[1](5) = S(-1);
  return f;
}

}  // namespace detail

namespace detail {

// The fifteen fields of a moment's row: u̇'s six coefficients (weights i ν(i−1+p, j+q)), v̇'s six
// (weights j ν(i+p, j−1+q)) and the divergence's three (weights ν(i, j), ν(i+1, j), ν(i, j+1)).
inline constexpr int kRowTerms = 15;

// For each twist component, the terms whose field can be non-zero there: 43 of the 90 products.
struct ComponentTerms {
  int count = 0;
  std::array<std::uint8_t, kRowTerms> terms{};
};

constexpr std::array<ComponentTerms, 6> component_terms() {
  std::array<std::uint8_t, kRowTerms> support{};
  for (int t = 0; t < 6; ++t) {
    support[static_cast<std::size_t>(t)] = kFieldSupportU[t];
    support[static_cast<std::size_t>(6 + t)] = kFieldSupportV[t];
  }
  support[12] = kFieldSupportU[1] | kFieldSupportV[2];  // D's 1: ∂u̇/∂u + ∂v̇/∂v
  support[13] = kFieldSupportU[3] | kFieldSupportV[4];  // D's u
  support[14] = kFieldSupportU[4] | kFieldSupportV[5];  // D's v
  std::array<ComponentTerms, 6> out{};
  for (int k = 0; k < 6; ++k) {
    for (int t = 0; t < kRowTerms; ++t) {
      if (((static_cast<unsigned>(support[static_cast<std::size_t>(t)]) >> static_cast<unsigned>(k)) & 1U) != 0U) {
        auto& c = out[static_cast<std::size_t>(k)];
        c.terms[static_cast<std::size_t>(c.count++)] = static_cast<std::uint8_t>(t);
      }
    }
  }
  return out;
}

inline constexpr std::array<ComponentTerms, 6> kComponentTerms = component_terms();

// Component K of a row: the sum over the terms whose field can be non-zero there, unrolled at
// compile time (every weight and coefficient at a fixed offset).
template <int K, typename S, std::size_t... N>
[[gnu::always_inline]] inline S exact_row_component(const std::array<S, kRowTerms>& weights,
                                                    const std::array<TwistRow<S>, kRowTerms>& fields,
                                                    std::index_sequence<N...> /*terms*/) {
  constexpr const ComponentTerms& component = kComponentTerms[static_cast<std::size_t>(K)];
  fixed::ProductSum<S> sum;
  (sum.add(weights[component.terms[N]], fields[component.terms[N]][static_cast<int>(K)]), ...);
  return sum.value();
}

template <typename S, int... K>
[[gnu::always_inline]] inline TwistRow<S> exact_row_components(const std::array<S, kRowTerms>& weights,
                                                               const std::array<TwistRow<S>, kRowTerms>& fields,
                                                               std::integer_sequence<int, K...> /*components*/) {
  TwistRow<S> row;
  constexpr auto terms = [](int k) {
    return static_cast<std::size_t>(kComponentTerms[static_cast<std::size_t>(k)].count);
  };
  ((row[K] = exact_row_component<K>(weights, fields, std::make_index_sequence<terms(K)>())), ...);
  return row;
}

// The same components as a loop over each component's terms: the same exact sums, for a core where
// unrolling costs more flash than it saves time (kernel.hpp).
template <typename S>
TwistRow<S> exact_row_components_looped(const std::array<S, kRowTerms>& weights,
                                        const std::array<TwistRow<S>, kRowTerms>& fields) {
  TwistRow<S> row;
  for (int k = 0; k < 6; ++k) {
    const ComponentTerms& component = kComponentTerms[static_cast<std::size_t>(k)];
    fixed::ProductSum<S> sum;
    for (int n = 0; n < component.count; ++n) {
      const std::size_t t = component.terms[static_cast<std::size_t>(n)];
      sum.add(weights[t], fields[t][k]);
    }
    row[k] = sum.value();
  }
  return row;
}

// The twist row of ν̇_ij for an exact (fixed-point) scalar: each component's products of a weight
// and a field coefficient summed exactly and rounded once (product_sum.hpp), rather than rounded
// and range-checked term by term (≤ ½ ulp where the term-by-term sum was off by up to 6 ulp), over
// the coefficients that can be non-zero only, at a product and two 64-bit adds a term.
template <typename S, typename Moment, bool Unrolled = kUnrolledKernels>
VSERVO_KERNEL TwistRow<S> exact_moment_row(int i, int j, const std::array<TwistRow<S>, kRowTerms>& fields, bool dense,
                                           const Moment& nu) {
  std::array<S, kRowTerms> weights{};
  for (std::size_t t = 0; t < 6; ++t) {
    const int p = kMonomialU[t];
    const int q = kMonomialV[t];
    if (i > 0) weights[t] = integer_multiple(i, nu(i - 1 + p, j + q));
    if (j > 0) weights[6 + t] = integer_multiple(j, nu(i + p, j - 1 + q));
  }
  if (dense) {  // δ = 1
    weights[12] = nu(i, j);
    weights[13] = nu(i + 1, j);
    weights[14] = nu(i, j + 1);
  }
  if constexpr (Unrolled) {
    return exact_row_components(weights, fields, std::make_integer_sequence<int, 6>());
  } else {
    return exact_row_components_looped(weights, fields);
  }
}

}  // namespace detail

// The normalised moments as Jets carrying their interaction rows, up to the given order (at most
// kMaxInteractionOrder: a row of order n reads the moments of order n + 1). Above it, and at order
// 6 always, the gradient is left zero: no feature of that order is read (FeatureConfig's
// highest_order).
template <typename S, bool Unrolled = kUnrolledKernels>
VSERVO_FLATTEN MomentArray<Jet<S, 6>> normalised_moment_jets(const NormalisedMoments<S>& n, const Plane<S>& plane,
                                                             int order = kMaxInteractionOrder) {
  using Row = detail::TwistRow<S>;
  const detail::ScaledMotionField<S> f = detail::scaled_motion_field(n, plane);
  // D = ∂u̇/∂u + ∂v̇/∂v: coefficients of 1, u, v.
  const Row divergence[3] = {f.u[1] + f.v[2], S(2) * f.u[3] + f.v[4], f.u[4] + S(2) * f.v[5]};
  auto nu = [&](int i, int j) {
    return i < 0 || j < 0 ? S(0) : n.eta[static_cast<std::size_t>(moment_index(i, j))];
  };
  const int row_order = order < kMaxInteractionOrder ? order : kMaxInteractionOrder;
  std::array<Row, detail::kRowTerms> fields;
  for (std::size_t t = 0; t < 6; ++t) {
    fields[t] = f.u[t];
    fields[6 + t] = f.v[t];
  }
  for (std::size_t t = 0; t < 3; ++t) fields[12 + t] = divergence[t];
  MomentArray<Jet<S, 6>> jets{};
  for_each_moment(kMaxMomentOrder, [&](int i, int j, int index) {
    auto& jet = jets[static_cast<std::size_t>(index)];
    jet.a = n.eta[static_cast<std::size_t>(index)];
    if (i + j > row_order) return;
    if constexpr (std::numeric_limits<S>::is_exact) {
      jet.v = detail::exact_moment_row<S, decltype(nu), Unrolled>(i, j, fields, n.kind == MomentKind::dense, nu);
    } else {
      for (std::size_t t = 0; t < 6; ++t) {
        const int p = detail::kMonomialU[t];
        const int q = detail::kMonomialV[t];
        if (i > 0) jet.v += S(i) * nu(i - 1 + p, j + q) * f.u[t];
        if (j > 0) jet.v += S(j) * nu(i + p, j - 1 + q) * f.v[t];
      }
      if (n.kind == MomentKind::dense) {  // δ = 1
        jet.v += nu(i, j) * divergence[0] + nu(i + 1, j) * divergence[1] + nu(i, j + 1) * divergence[2];
      }
    }
  });
  return jets;
}

}  // namespace vservo
