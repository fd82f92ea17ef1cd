// Moment invariants that drive the rotations ω_x, ω_y of the camera (paper §2.1; the fourth and
// fifth features of the decoupled set). Every one is a ratio of polynomials in the centred moments,
// homogeneous of the same degree in numerator and denominator, hence invariant to image
// translation and scale; all but s_x, s_y are also invariant to rotation about the optical axis.
//
// Two families, both from Tahri & Chaumette:
//  - c1 … c10: ratios of the polynomial invariants I1 … I15 of orders 2 to 5 ("Application of
//    moment invariants to visual servoing", ICRA 2003; the numbering of ViSP's
//    vpMomentCInvariant): c1 = I1/I2, c2 = I3/I4, c3 = I5/I6, c4 = I7/I6, c5 = I8/I6, c6 = I9/I6,
//    c7 = I11/I10, c8 = I12/I10, c9 = I13/I15, c10 = I14/I15.
//  - s_x, s_y, P_x, P_y, built on orders 2 and 3 ("Point-based and region-based image moments for
//    visual servoing of planar objects", T-RO 21(6), 2005). s_x, s_y are linear in the third-order
//    moments, which is what lets them see ω_x, ω_y for centro-symmetric objects (where every
//    other choice has a zero row at the desired pose); the price is that (s_x, s_y) turns with the
//    image: rotating the image by θ rotates the vector (s_x, s_y) by −θ.
//
// The area-like normaliser `a` in K and P_y is m00 for both kinds of moments: the area of a dense
// region, the number of points of a point set. (With a = μ20 + μ02 for point sets, as in ViSP,
// s_x, s_y and P_y would scale with the object; m00 keeps them invariant, see the tests.)
#pragma once

#include <cmath>
#include <cstdint>

#include "vservo/common/centred_moments.hpp"
#include "vservo/common/jet.hpp"

namespace vservo {

enum class Invariant : std::uint8_t { c1, c2, c3, c4, c5, c6, c7, c8, c9, c10, sx, sy, px, py };

inline constexpr int kInvariantCount = 14;

constexpr const char* invariant_name(Invariant k) {
  constexpr const char* names[kInvariantCount] = {"c1", "c2", "c3", "c4", "c5", "c6", "c7",
                                                  "c8", "c9", "c10", "sx", "sy", "px", "py"};
  return names[static_cast<int>(k)];
}

// Highest centred-moment order the invariant reads.
constexpr int invariant_order(Invariant k) {
  switch (k) {
    case Invariant::c1: case Invariant::px: return 2;
    case Invariant::c7: case Invariant::c8: return 4;
    case Invariant::c9: case Invariant::c10: return 5;
    default: return 3;
  }
}

// Whether numerator and denominator are homogeneous of the same degree in the moments of each
// order separately (c1 … c10, P_x): scaling the centred moments of one order then leaves the ratio
// unchanged. s_x, s_y and P_y mix orders 2 and 3 in one product.
constexpr bool is_homogeneous_per_order(Invariant k) {
  return k != Invariant::sx && k != Invariant::sy && k != Invariant::py;
}

// Numerator and denominator, kept apart so that callers can reject a vanishing denominator.
template <typename T>
struct Ratio {
  T numerator;
  T denominator;
};

template <typename T>
Ratio<T> invariant_ratio(Invariant kind, const MomentArray<T>& mu_all, const T& m00) {
  using std::sqrt;
  auto u = [&](int i, int j) -> const T& { return mu(mu_all, i, j); };
  auto sq = [](const T& x) { return x * x; };
  // An integer coefficient as the factor it is: on Jets a scaling (jet.hpp), the same result as the
  // product by a constant Jet, whose zero gradient would be multiplied too.
  auto k = [](int n) { return ConstantFactorOf<T>(n); };
  const T& u20 = u(2, 0); const T& u11 = u(1, 1); const T& u02 = u(0, 2);
  const T& u30 = u(3, 0); const T& u21 = u(2, 1); const T& u12 = u(1, 2); const T& u03 = u(0, 3);

  // Orders 2 and 3 of the T-RO 2005 family, as complex-like pairs (c, s), computed in the cases
  // that read them only: in fixed point and on Jets every product is work the compiler may not drop
  // (a saturation is counted), and most calls are for the c family.
  struct SecondAndThirdOrder {
    T c1, s1, c2, s2, c3, s3;
    T second_power;  // |μ20 − μ02 + 2iμ11|²
    T spread;        // μ20 + μ02
  };
  auto t_ro = [&] {
    SecondAndThirdOrder o{u20 - u02, k(2) * u11, u03 - k(3) * u21, u30 - k(3) * u12, T(0), T(0), T(0), u20 + u02};
    o.c3 = sq(o.c1) - sq(o.s1);
    o.s3 = k(2) * o.s1 * o.c1;
    o.second_power = sq(o.c1) + sq(o.s1);
    return o;
  };

  // Fourth- and fifth-order polynomial invariants (ICRA 2003).
  auto i10 = [&] { return u(4, 0) * u(0, 4) - k(4) * u(3, 1) * u(1, 3) + k(3) * sq(u(2, 2)); };
  auto i15 = [&] {
    return sq(u(5, 0) - k(10) * u(3, 2) + k(5) * u(1, 4)) + sq(u(0, 5) - k(10) * u(2, 3) + k(5) * u(4, 1));
  };
  // Third-order invariants of degree 4: the common denominator of c3 … c6.
  auto i6 = [&] {
    return k(3) * sq(sq(u12)) + k(2) * u30 * u12 * sq(u12) + (k(3) * sq(u30) - k(6) * u03 * u21) * sq(u12) -
           k(6) * u30 * u21 * (u21 + u03) * u12 + k(2) * sq(u30) * sq(u03) + k(2) * u21 * sq(u21) * u03 +
           k(3) * sq(u21) * sq(u03) + k(3) * sq(sq(u21));
  };

  switch (kind) {
    case Invariant::c1:
      return {sq(u11) - u20 * u02, sq(u20 - u02) + k(4) * sq(u11)};
    case Invariant::c2:
      return {sq(u30 - k(3) * u12) + sq(u03 - k(3) * u21), sq(u30 + u12) + sq(u21 + u03)};
    case Invariant::c3:
      return {-sq(u30) * sq(u03) + (k(-4) * u12 * sq(u12) + k(6) * u21 * u12 * u03) * u30 -
                  k(4) * u21 * sq(u21) * u03 + k(3) * sq(u21) * sq(u12),
              i6()};
    case Invariant::c4:
      return {(k(3) * u21 + k(2) * u03) * u12 * sq(u12) + k(3) * u30 * (u03 + k(2) * u21) * sq(u12) -
                  k(3) * u21 * (u30 + u03 + u21) * (u03 + u21 - u30) * u12 +
                  u30 * (-sq(u30) * u03 - k(2) * u21 * sq(u21) - k(3) * u03 * sq(u21) + u03 * sq(u03)),
              i6()};
    case Invariant::c5:
      return {k(3) * u03 * u21 * sq(u21) - k(2) * sq(u03) * sq(u21) + sq(u21) * sq(u30) +
                  k(3) * sq(u12) * u03 * u21 - u03 * u21 * sq(u30) - u03 * sq(u03) * u21 +
                  k(3) * u12 * sq(u12) * u30 - k(2) * sq(u12) * sq(u30) + sq(u12) * sq(u03) -
                  u12 * u30 * sq(u30) - u12 * u30 * sq(u03) + k(3) * u12 * u30 * sq(u21) -
                  k(6) * u12 * u30 * u03 * u21,
              i6()};
    case Invariant::c6:
      return {sq(sq(u03) + k(3) * u03 * u21 + u30 * (u30 + k(3) * u12)), i6()};
    case Invariant::c7:
      return {k(3) * sq(u(1, 3)) + k(2) * u(3, 1) * u(1, 3) - k(3) * (u(4, 0) + u(0, 4)) * u(2, 2) -
                  k(2) * u(4, 0) * u(0, 4) + k(3) * sq(u(3, 1)),
              i10()};
    case Invariant::c8:
      return {k(3) * sq(u(0, 4)) + (k(2) * u(4, 0) + k(12) * u(2, 2)) * u(0, 4) + k(3) * sq(u(4, 0)) +
                  k(12) * u(4, 0) * u(2, 2) + k(16) * u(3, 1) * u(1, 3),
              i10()};
    case Invariant::c9:
      return {sq(u(5, 0) + k(2) * u(3, 2) + u(1, 4)) + sq(u(0, 5) + k(2) * u(2, 3) + u(4, 1)), i15()};
    case Invariant::c10:
      return {sq(u(5, 0) - k(2) * u(3, 2) - k(3) * u(1, 4)) + sq(u(0, 5) - k(2) * u(2, 3) - k(3) * u(4, 1)),
              i15()};
    // K = I1 · I3^(3/2) / sqrt(a), with I1 = c1² + s1², I3 = μ20 + μ02.
    case Invariant::sx: {
      const SecondAndThirdOrder o = t_ro();
      return {(o.c2 * o.c3 + o.s2 * o.s3) * sqrt(m00), o.second_power * o.spread * sqrt(o.spread)};
    }
    case Invariant::sy: {
      const SecondAndThirdOrder o = t_ro();
      return {(o.s2 * o.c3 - o.c2 * o.s3) * sqrt(m00), o.second_power * o.spread * sqrt(o.spread)};
    }
    case Invariant::px: {
      const SecondAndThirdOrder o = t_ro();
      return {o.second_power, sq(o.spread)};
    }
    case Invariant::py: {
      const SecondAndThirdOrder o = t_ro();
      return {m00 * (sq(o.c2) + sq(o.s2)), sq(o.spread) * o.spread};
    }
  }
  return {T(0), T(0)};
}

}  // namespace vservo
