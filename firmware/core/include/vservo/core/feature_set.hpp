// The decoupled set of six moment features of paper §2 (Tahri & Chaumette, T-RO 21(6), 2005):
//
//   s = (xn, yn, an, r1, r2, α)
//
//   a  = m00 (dense) or μ20 + μ02 (points)       an = Z* sqrt(a*/a)       xn = an xg, yn = an yg
//   r1, r2: two moment invariants (invariant.hpp), α: orientation (orientation.hpp)
//
// At a fronto-parallel desired pose the translation block of L is −I and the invariants do not
// depend on translations: L* is block-triangular, which is what makes the scheme nearly decoupled.
// This file holds the choices (which invariants, how α is disambiguated) and the desired-pose
// constants (a*, Z*, the desired orientation signature) that the features need.
#pragma once

#include <cstdint>

#include <Eigen/Core>

#include "vservo/common/moment_set.hpp"
#include "vservo/core/invariant.hpp"
#include "vservo/core/orientation.hpp"

namespace vservo {

inline constexpr int kFeatureCount = 6;

enum FeatureIndex : int { kXn = 0, kYn = 1, kAn = 2, kR1 = 3, kR2 = 4, kAlpha = 5 };

template <typename S>
using FeatureVector = Eigen::Matrix<S, kFeatureCount, 1>;
template <typename S>
using InteractionMatrix = Eigen::Matrix<S, kFeatureCount, 6>;

enum class ObjectSymmetry : std::uint8_t {
  non_symmetric,    // e.g. the paper's object of complex shape, a triangle, a random point set
  centro_symmetric, // looks the same turned by π: rectangle, ellipse, parallelogram
};

struct FeatureConfig {
  Invariant first = Invariant::c5;
  Invariant second = Invariant::c7;
  AlphaMode alpha = AlphaMode::oriented;

  // Fixed defaults per object kind (docs/math.md, "Choosing the invariants"). No fixed pair is
  // good for every shape, so the recommended path is select_invariants (invariant_selection.hpp),
  // which picks the best-conditioned pair for the object at hand; these are the fallbacks:
  //  - non-symmetric dense regions: c5, c7 — the best median cond(L*) (50, worst 204) over
  //    vservo's ten dense test objects among pairs whose worst case stays below 300;
  //  - non-symmetric point sets: c8, c10 — the best median cond(L*) (7.0) over ten point sets;
  //  - centro-symmetric objects: s_x, s_y (the only choice whose ω_x, ω_y rows do not vanish at
  //    the desired pose) with α mod π.
  // The highest moment order the features read: the invariants' (invariant.hpp), at least α's
  // (order 2, and order 3 for its oriented signature). Moments above it need no interaction row.
  constexpr int highest_order() const {
    const int invariants = invariant_order(first) > invariant_order(second) ? invariant_order(first)
                                                                            : invariant_order(second);
    const int orientation = alpha == AlphaMode::oriented ? 3 : 2;
    return invariants > orientation ? invariants : orientation;
  }

  static constexpr FeatureConfig for_object(ObjectSymmetry symmetry, MomentKind kind = MomentKind::dense) {
    if (symmetry == ObjectSymmetry::centro_symmetric) {
      return FeatureConfig{Invariant::sx, Invariant::sy, AlphaMode::principal_axis};
    }
    return kind == MomentKind::dense ? FeatureConfig{Invariant::c5, Invariant::c7, AlphaMode::oriented}
                                     : FeatureConfig{Invariant::c8, Invariant::c10, AlphaMode::oriented};
  }
};

// What the features need to know about the desired pose.
template <typename S>
struct FeatureReference {
  // a* = desired_area · 2^desired_area_exponent: the area-like feature a of the desired image. The
  // exponent is 0 on the raw-moment path; the normalised path keeps a mantissa in [1, 2) and the
  // exponent apart, since a spans decades no fixed-point word holds (docs/math.md, "Fixed point").
  S desired_area = S(1);
  S desired_depth = S(1);  // Z*: the depth of the object at the desired pose (or its estimate)
  OrientationSignature<S> signature{};  // of the desired object, for oriented α
  int desired_area_exponent = 0;        // last: a reference written {a*, Z*, signature} means exponent 0
};

// Why features could not be computed. Values, not exceptions: the firmware never throws.
enum class FeatureStatus : std::uint8_t {
  ok,
  non_finite_input,       // a moment, the plane or a reference constant is NaN or infinite
  empty_region,           // m00 <= 0: nothing seen
  degenerate_spread,      // μ20 + μ02 <= 0: a single point, or all points on top of each other
  undefined_orientation,  // isotropic second moments (disc, square): α has no principal axis
  ambiguous_orientation,  // oriented α asked of an object without third-order signature
  vanishing_invariant,    // the denominator of a selected invariant is zero for this object
  non_finite_features,    // overflow or underflow along the way
  unexplained_moments,    // no pose of the desired plane explains the measured moments
};

constexpr const char* to_string(FeatureStatus status) {
  switch (status) {
    case FeatureStatus::ok: return "ok";
    case FeatureStatus::non_finite_input: return "non-finite input";
    case FeatureStatus::empty_region: return "empty region (m00 <= 0)";
    case FeatureStatus::degenerate_spread: return "degenerate spread (mu20 + mu02 <= 0)";
    case FeatureStatus::undefined_orientation: return "orientation undefined (isotropic second-order moments)";
    case FeatureStatus::ambiguous_orientation: return "orientation ambiguous (object too symmetric for oriented alpha)";
    case FeatureStatus::vanishing_invariant: return "selected invariant has a vanishing denominator";
    case FeatureStatus::non_finite_features: return "non-finite features";
    case FeatureStatus::unexplained_moments: return "no pose of the object plane explains the moments";
  }
  return "unknown";
}

// Relative anisotropy |μ20 − μ02 + 2iμ11| / (μ20 + μ02) below which α is refused: the sensitivity
// of α to noise grows as its inverse.
template <typename S>
constexpr S kMinAnisotropy = S(1e-3);

// Size of the normalised third-order signature below which the object counts as centro-symmetric
// for oriented α (a triangle has about 0.4, a rectangle 0).
template <typename S>
constexpr S kMinSignature = S(0.02);

}  // namespace vservo
