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
#include <limits>

#include <Eigen/Core>

#include "vservo/common/jet.hpp"
#include "vservo/common/kernel.hpp"
#include "vservo/common/normalised_moments.hpp"
#include "vservo/core/flatten.hpp"
#include "vservo/core/plane.hpp"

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

// row += c · field. In fixed point over the field's non-zero coefficients only, as a kernel
// (kernel.hpp): the motion field is sparse (17 of the 36 coefficients of u̇, 17 of v̇; the
// divergence 9 of 18), and c · 0 = 0 and x + 0 = x exactly, so skipping them leaves every sum the
// same, bit for bit, for a third of the products. (The divergence's three terms are then added one
// by one rather than summed first: exact sums, the same result unless a partial sum saturates.)
template <typename S>
VSERVO_KERNEL void add_scaled_nonzero_coefficients(TwistRow<S>& row, const S& c, const TwistRow<S>& field) {
  for (int k = 0; k < 6; ++k) {
    if (!(field[k] == S(0))) row[k] += c * field[k];
  }
}

template <typename S>
void add_scaled(TwistRow<S>& row, const S& c, const TwistRow<S>& field) {
  if constexpr (std::numeric_limits<S>::is_exact) {
    add_scaled_nonzero_coefficients(row, c, field);
  } else {
    row += c * field;
  }
}

}  // namespace detail

// The normalised moments as Jets carrying their interaction rows. Order 6 has no row (it would
// read order 7): its gradient is left zero, and no feature reads it (kMaxInteractionOrder).
template <typename S>
VSERVO_FLATTEN MomentArray<Jet<S, 6>> normalised_moment_jets(const NormalisedMoments<S>& n, const Plane<S>& plane) {
  using Row = detail::TwistRow<S>;
  const detail::ScaledMotionField<S> f = detail::scaled_motion_field(n, plane);
  // D = ∂u̇/∂u + ∂v̇/∂v: coefficients of 1, u, v.
  const Row d0 = f.u[1] + f.v[2];
  const Row du = S(2) * f.u[3] + f.v[4];
  const Row dv = f.u[4] + S(2) * f.v[5];
  auto nu = [&](int i, int j) {
    return i < 0 || j < 0 ? S(0) : n.eta[static_cast<std::size_t>(moment_index(i, j))];
  };
  MomentArray<Jet<S, 6>> jets{};
  for_each_moment(kMaxMomentOrder, [&](int i, int j, int index) {
    auto& jet = jets[static_cast<std::size_t>(index)];
    jet.a = n.eta[static_cast<std::size_t>(index)];
    jet.v.setZero();
    if (i + j > kMaxInteractionOrder) return;
    for (std::size_t t = 0; t < 6; ++t) {
      const int p = detail::kMonomialU[t];
      const int q = detail::kMonomialV[t];
      if (i > 0) detail::add_scaled(jet.v, S(i) * nu(i - 1 + p, j + q), f.u[t]);
      if (j > 0) detail::add_scaled(jet.v, S(j) * nu(i + p, j - 1 + q), f.v[t]);
    }
    if (n.kind == MomentKind::dense) {  // δ = 1
      if constexpr (std::numeric_limits<S>::is_exact) {
        detail::add_scaled_nonzero_coefficients(jet.v, nu(i, j), d0);
        detail::add_scaled_nonzero_coefficients(jet.v, nu(i + 1, j), du);
        detail::add_scaled_nonzero_coefficients(jet.v, nu(i, j + 1), dv);
      } else {
        jet.v += nu(i, j) * d0 + nu(i + 1, j) * du + nu(i, j + 1) * dv;
      }
    }
  });
  return jets;
}

}  // namespace vservo
