// Computing the decoupled feature vector s = (xn, yn, an, r1, r2, α) from a moment set
// (feature_set.hpp has the definitions and the choices).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>

#include "vservo/common/centred_moments.hpp"
#include "vservo/common/jet.hpp"
#include "vservo/common/moment_set.hpp"
#include "vservo/core/centred_moments_at_origin.hpp"
#include "vservo/core/exact_invariant.hpp"
#include "vservo/core/feature_set.hpp"
#include "vservo/core/flatten.hpp"

namespace vservo {

template <typename S>
bool all_finite(const MomentSet<S>& moments) {
  return std::all_of(moments.m.begin(), moments.m.end(), [](const S& v) {
    using std::isfinite;
    return isfinite(v);
  });
}

// The checks every moment set passes before any feature is computed from it.
template <typename S>
FeatureStatus validate_moments(const MomentSet<S>& moments) {
  if (!all_finite(moments)) return FeatureStatus::non_finite_input;
  if (!(moments.m[0] > S(0))) return FeatureStatus::empty_region;
  return FeatureStatus::ok;
}

// Whether the centred second moments show any spread. Centring cancels m20 against m10²/m00
// (and m02 against m01²/m00): for a single point or a region of nil extent the exact spread is 0,
// but rounding leaves a residue of a few ε·(m20 + m02) of either sign — positive under fused
// multiply-add, which the Cortex-M builds contract to. A spread within 16 ε of the raw second
// moments is no spread (a real object would have to be ~10⁻⁷ of its distance off the optical axis
// in size to be refused).
template <typename T>
bool has_spread(const MomentArray<T>& m, const T& spread) {
  using S = decltype(value_of(spread));
  const S raw = value_of(m[moment_index(2, 0)]) + value_of(m[moment_index(0, 2)]);
  return value_of(spread) > S(16) * std::numeric_limits<S>::epsilon() * raw;
}

template <typename T>
auto values_of(const MomentArray<T>& a) {
  using S = decltype(value_of(a[0]));
  MomentArray<S> v{};
  for (std::size_t k = 0; k < a.size(); ++k) v[k] = value_of(a[k]);
  return v;
}

// The image frame a moment array is taken in: image coordinates x = cx + u / inverse_scale,
// y = cy + v / inverse_scale for the moments' coordinates (u, v), and the ratio a*/a_unit of the
// desired area to the area the array's a is counted in. Raw moments are in the identity frame
// (cx = cy = 0, inverse_scale 1, area_ratio a*); the wire's normalised moments
// (normalised_features.hpp) in the frame centred on the centroid and scaled by r, where every
// quantity is O(1) (docs/math.md, "The feature path in fixed point").
template <typename S>
struct FeatureFrame {
  S cx = S(0);
  S cy = S(0);
  S inverse_scale = S(1);
  S area_ratio = S(1);
};

// The centred moments with each order n = 3 … 5 multiplied by 2^k_n, k_n ≤ 12 the largest that
// keeps the order's largest |μ| below 1 and 2^k_n within an eighth of the format's range: exact (a
// shift), and it brings the invariants' factors from a few ulp to full resolution in fixed point.
template <typename T>
MomentArray<T> scaled_to_unit_per_order(const MomentArray<T>& mu_all, int order = kMaxInteractionOrder) {
  using S = decltype(value_of(mu_all[0]));
  using std::abs;
  MomentArray<T> out = mu_all;
  for (int n = 3; n <= order; ++n) {
    S largest = S(0);
    for (int j = 0; j <= n; ++j) {
      const S v = abs(value_of(mu(mu_all, n - j, j)));
      if (v > largest) largest = v;
    }
    // At most 2¹², and never beyond an eighth of the format's range (Q11.20: 2⁸, its four more
    // fraction bits need four fewer doublings), so that the factor itself and the scaled rows fit.
    S factor = S(1);
    const S largest_factor = std::numeric_limits<S>::max() / S(8);
    for (int k = 0; k < 12 && largest * S(2) < S(1) && factor < largest_factor; ++k) {
      largest = largest * S(2);
      factor = factor * S(2);
    }
    for (int j = 0; j <= n; ++j) {
      auto& v = out[static_cast<std::size_t>(moment_index(n - j, j))];
      v = v * factor;
    }
  }
  return out;
}

// Core of the feature computation, generic in T (scalar or Jet) so that the interaction matrix
// comes from the very code that computes the features. Precondition: validate_moments passed.
// The invariants, α and its signature are functions of the centred moments that do not change when
// the coordinates are scaled (invariant.hpp, orientation.hpp), so only xn, yn, an read the frame.
template <typename T, typename S>
VSERVO_FLATTEN FeatureStatus evaluate_features(const MomentArray<T>& m, MomentKind kind, const FeatureConfig& config,
                                const FeatureReference<S>& reference, const FeatureFrame<S>& frame,
                                std::array<T, kFeatureCount>& s) {
  using std::isfinite;
  using std::sqrt;
  const T& m00 = m[0];
  const int order = config.highest_order();
  const MomentArray<T> mu_all = centred_moments_at_origin(m, order);
  const T spread = mu(mu_all, 2, 0) + mu(mu_all, 0, 2);
  if (!has_spread(m, spread)) return FeatureStatus::degenerate_spread;

  // Normalised area and centre of gravity (Tahri & Chaumette 2005).
  const T a = kind == MomentKind::dense ? m00 : spread;
  const T an = reference.desired_depth * sqrt(frame.area_ratio / a);
  s[kXn] = an * (frame.cx + (m[moment_index(1, 0)] / m00) / frame.inverse_scale);
  s[kYn] = an * (frame.cy + (m[moment_index(0, 1)] / m00) / frame.inverse_scale);
  s[kAn] = an;

  const Invariant chosen[2] = {config.first, config.second};
  // In fixed point the invariants of orders 3 … 5 are products of up to four small moments, a few
  // ulp: each of those orders is first scaled by a power of two towards unit size, which leaves
  // every per-order homogeneous ratio unchanged (and is exact in floating point, where it is skipped).
  const MomentArray<T> mu_scaled = std::numeric_limits<S>::is_exact ? scaled_to_unit_per_order(mu_all, order) : mu_all;
  for (int k = 0; k < 2; ++k) {
    const Ratio<T> r = invariant_ratio(chosen[k], is_homogeneous_per_order(chosen[k]) ? mu_scaled : mu_all, m00);
    if (value_of(r.denominator) == S(0)) return FeatureStatus::vanishing_invariant;
    s[static_cast<std::size_t>(kR1 + k)] = r.numerator / r.denominator;
  }
  if constexpr (std::numeric_limits<S>::is_exact) {
    // Fixed point: the values from the exact polynomials (exact_invariant.hpp), the derivatives
    // (the interaction rows) as the rounded arithmetic gives them.
    const MomentArray<S> scaled_values = values_of(mu_scaled);
    for (int k = 0; k < 2; ++k) {
      const ExactInvariant<S> exact = exact_invariant(chosen[k], scaled_values, value_of(m00));
      if (exact.ok) set_value(s[static_cast<std::size_t>(kR1 + k)], exact.value);
    }
  }

  // The branches below look at values only: they choose, they are not differentiated.
  const MomentArray<S> mu_values = values_of(mu_all);
  const Ratio<S> anisotropy = invariant_ratio(Invariant::px, mu_values, value_of(m00));  // |μ20 − μ02 + 2iμ11|² / spread²
  if (!(anisotropy.numerator > kMinAnisotropy<S> * kMinAnisotropy<S> * anisotropy.denominator)) {
    return FeatureStatus::undefined_orientation;
  }
  T alpha = principal_axis_angle(mu_all);
  if (config.alpha == AlphaMode::oriented) {
    const OrientationSignature<S> signature = orientation_signature(mu_values, value_of(m00), value_of(alpha));
    if (signature_dot(signature, reference.signature) < S(0)) alpha = alpha + kPi<S>;
  }
  s[kAlpha] = alpha;

  const bool finite = std::all_of(s.begin(), s.end(), [](const T& f) { return isfinite(value_of(f)); });
  return finite ? FeatureStatus::ok : FeatureStatus::non_finite_features;
}

// Raw moments: the identity frame (cx + q / 1 and a*/a are what they were, bit for bit).
template <typename T, typename S>
FeatureStatus evaluate_features(const MomentArray<T>& m, MomentKind kind, const FeatureConfig& config,
                                const FeatureReference<S>& reference, std::array<T, kFeatureCount>& s) {
  FeatureFrame<S> frame;
  frame.area_ratio = reference.desired_area;
  return evaluate_features(m, kind, config, reference, frame, s);
}

template <typename S>
struct FeatureEvaluation {
  FeatureStatus status = FeatureStatus::ok;
  FeatureVector<S> s = FeatureVector<S>::Zero();
};

// The features alone (no interaction matrix).
template <typename S>
FeatureEvaluation<S> compute_features(const MomentSet<S>& moments, const FeatureConfig& config,
                                      const FeatureReference<S>& reference) {
  FeatureEvaluation<S> out;
  out.status = validate_moments(moments);
  if (out.status != FeatureStatus::ok) return out;
  std::array<S, kFeatureCount> s{};
  out.status = evaluate_features(moments.m, moments.kind, config, reference, s);
  if (out.status == FeatureStatus::ok) out.s = Eigen::Map<const FeatureVector<S>>(s.data());
  return out;
}

template <typename S>
struct ReferenceResult {
  FeatureStatus status = FeatureStatus::ok;
  FeatureReference<S> reference;
};

// The desired-pose constants from the desired moments and the desired depth Z* (the true one, or
// the estimate the controller is given). For oriented α the desired signature is flipped so that its
// largest component is positive: that fixes α* among α*, α* + π once and for all.
// The desired object's orientation signature made the reference of oriented α: refused (false)
// when too small to orient by (a centro-symmetric object), else signed so that its largest
// component is positive — the convention that lifts α's ambiguity of π (docs/math.md).
template <typename S>
bool orient_reference_signature(OrientationSignature<S>& signature) {
  using std::abs;  // the scalar's own abs by ADL (fixed point), std::abs for float and double
  if (!(signature_norm(signature) > kMinSignature<S>)) return false;
  std::size_t largest = 0;
  for (std::size_t k = 1; k < signature.size(); ++k) {
    if (abs(signature[k]) > abs(signature[largest])) largest = k;
  }
  if (signature[largest] < S(0)) std::transform(signature.begin(), signature.end(), signature.begin(), std::negate<S>());
  return true;
}

template <typename S>
ReferenceResult<S> make_feature_reference(const MomentSet<S>& desired, S desired_depth, const FeatureConfig& config) {
  using std::abs;
  using std::isfinite;
  ReferenceResult<S> out;
  out.status = validate_moments(desired);
  if (out.status != FeatureStatus::ok) return out;
  if (!isfinite(desired_depth) || !(desired_depth > S(0))) {
    out.status = FeatureStatus::non_finite_input;
    return out;
  }
  const MomentArray<S> mu_all = centred_moments(desired.m, kMaxInteractionOrder);
  const S spread = mu(mu_all, 2, 0) + mu(mu_all, 0, 2);
  if (!has_spread(desired.m, spread)) {
    out.status = FeatureStatus::degenerate_spread;
    return out;
  }
  out.reference.desired_depth = desired_depth;
  out.reference.desired_area = desired.kind == MomentKind::dense ? desired.m[0] : spread;
  if (config.alpha == AlphaMode::oriented) {
    OrientationSignature<S> signature = orientation_signature(mu_all, desired.m[0], principal_axis_angle(mu_all));
    if (!orient_reference_signature(signature)) {
      out.status = FeatureStatus::ambiguous_orientation;
      return out;
    }
    out.reference.signature = signature;
  }
  return out;
}

}  // namespace vservo
