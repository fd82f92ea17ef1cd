// The decoupled features and their interaction matrix from the wire's normalised moments
// (normalised_moments.hpp) instead of raw moments: the path a fixed-point scalar can take
// (docs/math.md, "The feature path in fixed point").
//
// With u = (x − xg)/r, v = (y − yg)/r the η are the moments of the object in (u, v) per unit m00:
//  - the invariants, α and α's signature are ratios homogeneous in the centred moments and their
//    scale (invariant.hpp, orientation.hpp): the same functions of the η as of the μ, with m00 → 1;
//  - xg = cx + ν10/(ν00 · r⁻¹): its value is the wire's centroid, its row r ν̇10 (the centroid of
//    the moving region in the held frame);
//  - an = Z* sqrt(a*/a) = Z* sqrt((a*/a_now) / a_ν), a_ν = ν00 (dense) or ν20 + ν02 (points): 1 in
//    value, its row ȧ/a; a*/a_now is the ratio of two binary-scaled areas, an O(1) number.
// The rows come from the same feature code run on Jets seeded with the ν rows
// (normalised_moment_interaction.hpp), the chain rule L_f = Σ ∂f/∂ν_ij · L_νij, exactly as the
// raw path seeds raw moments (feature_interaction.hpp). Both paths are the same function of the
// same object: in double they agree to rounding (normalised_features_test).
#pragma once

#include <algorithm>
#include <array>
#include <functional>
#include <limits>

#include "vservo/common/normalised_moments.hpp"
#include "vservo/core/feature_interaction.hpp"
#include "vservo/core/moment_features.hpp"
#include "vservo/core/normalised_moment_interaction.hpp"

namespace vservo {

// The checks a normalised set passes first: an area, a spread, η00 = 1 and a centred frame.
template <typename S>
FeatureStatus validate_moments(const NormalisedMoments<S>& n) {
  using std::isfinite;
  const bool finite = isfinite(n.xg) && isfinite(n.yg) && isfinite(n.r) && isfinite(n.inverse_r) &&
                      isfinite(n.area.mantissa) &&
                      std::all_of(n.eta.begin(), n.eta.end(), [](const S& v) { return isfinite(v); });
  if (!finite) return FeatureStatus::non_finite_input;
  if (!(n.area.mantissa > S(0))) return FeatureStatus::empty_region;
  if (!(n.r > S(0)) || !(n.inverse_r > S(0))) return FeatureStatus::degenerate_spread;
  return FeatureStatus::ok;
}

// The frame of the η: centred on the centroid, scaled by r, areas relative to the current a.
template <typename S>
FeatureFrame<S> normalised_frame(const NormalisedMoments<S>& n, const FeatureReference<S>& reference) {
  FeatureFrame<S> frame;
  frame.cx = n.xg;
  frame.cy = n.yg;
  frame.inverse_scale = n.inverse_r;
  frame.area_ratio = ratio(BinaryScaled<S>{reference.desired_area, reference.desired_area_exponent}, n.area);
  return frame;
}

template <typename S>
FeatureEvaluation<S> compute_features(const NormalisedMoments<S>& n, const FeatureConfig& config,
                                      const FeatureReference<S>& reference) {
  FeatureEvaluation<S> out;
  out.status = validate_moments(n);
  if (out.status != FeatureStatus::ok) return out;
  std::array<S, kFeatureCount> s{};
  out.status = evaluate_features(n.eta, n.kind, config, reference, normalised_frame(n, reference), s);
  if (out.status == FeatureStatus::ok) out.s = Eigen::Map<const FeatureVector<S>>(s.data());
  return out;
}

template <typename S>
FeatureSample<S> compute_features_and_interaction(const NormalisedMoments<S>& n, const Plane<S>& plane,
                                                  const FeatureConfig& config,
                                                  const FeatureReference<S>& reference) {
  FeatureSample<S> out;
  out.status = validate_moments(n);
  if (out.status == FeatureStatus::ok && !plane_is_finite(plane)) out.status = FeatureStatus::non_finite_input;
  if (out.status != FeatureStatus::ok) return out;
  std::array<MomentJet<S>, kFeatureCount> f{};
  out.status = evaluate_features(normalised_moment_jets(n, plane, config.highest_order()), n.kind, config, reference,
                                 normalised_frame(n, reference), f);
  if (out.status != FeatureStatus::ok) return out;
  take_feature_jets(f, out);
  return out;
}

// The desired-pose constants from the desired normalised moments (make_feature_reference's, with
// a* kept binary-scaled and the signature from the η: sqrt(m00) μ3 / (μ20 + μ02)^(3/2) = η3).
template <typename S>
ReferenceResult<S> make_feature_reference(const NormalisedMoments<S>& desired, S desired_depth,
                                          const FeatureConfig& config) {
  using std::abs;
  using std::isfinite;
  ReferenceResult<S> out;
  out.status = validate_moments(desired);
  if (out.status != FeatureStatus::ok) return out;
  if (!isfinite(desired_depth) || !(desired_depth > S(0))) {
    out.status = FeatureStatus::non_finite_input;
    return out;
  }
  out.reference.desired_depth = desired_depth;
  out.reference.desired_area = desired.area.mantissa;
  out.reference.desired_area_exponent = desired.area.exponent;
  if (config.alpha == AlphaMode::oriented) {
    OrientationSignature<S> signature =
        orientation_signature(desired.eta, S(1), principal_axis_angle(desired.eta));
    if (!orient_reference_signature(signature)) {
      out.status = FeatureStatus::ambiguous_orientation;
      return out;
    }
    out.reference.signature = signature;
  }
  return out;
}

}  // namespace vservo
