// Edge-level (structured) outlier test of the robust pose (Comport et al. 2006 reject outliers
// site by site; a coherent line of outliers — an occluder's straight border next to a model edge,
// a silhouette next to a face seen edge-on — is not rejected by Tukey's weights: the pose bends
// until those sites fit). Each model feature's sites are tested as a group, by deletion
// (Cook 1977, extended to groups): the pose the other features give on their own is one
// Gauss–Newton step from the robust pose,
//   v₋G = (H − H_G)⁻¹ g_G,   H = Σ w² LᵀL + Λ,   H_G = Σ_G w² LᵀL,   g_G = Σ_G w² Lᵀe
// (at convergence Σ w² Lᵀe + Λξ = 0, so removing G moves the pose by v₋G), and the group's
// residuals predicted there, e + L v₋G, are fitted by an offset and a slope along the feature,
// θ = (a, b). Against its covariance — the pose's uncertainty without G, σ² A (H − H_G)⁻¹ Aᵀ
// (A maps the twist to θ), plus the measurement's, the group counted as two independent
// measurements (sites along one edge share texture and blur, their errors are not independent) —
// χ² = θᵀ C⁻¹ θ. A feature far beyond χ²₂ disagrees with the rest of the model: the
// measurements, not the pose, are wrong.
#pragma once

#include <vector>

#include "vservo/tracker/pose_estimator.hpp"

namespace vservo::tracker {

struct EdgeConsistencySettings {
  double chi2_threshold = 13.8;  // χ²₂ at p = 0.001: a consistent edge is dropped once in a thousand
  int min_sites = 4;             // an offset and a slope need a few sites beyond the two they fix
};

struct FeatureInconsistency {
  int feature = -1;  // −1 when every tested feature is consistent
  double chi2 = 0.0;
};

// observations[i] belongs to feature features[i], at position positions[i] along it (any unit);
// `estimate` is estimate_pose's result for these observations with `settings`. Only line and limb
// features are tested (a circle's sites lie around an ellipse, not along a line). Returns the
// feature of largest χ² above the threshold.
FeatureInconsistency most_inconsistent_feature(const std::vector<EdgeObservation>& observations,
                                               const std::vector<int>& features, const std::vector<double>& positions,
                                               const PoseEstimate& estimate, const PoseEstimatorSettings& settings,
                                               const EdgeConsistencySettings& consistency);

}  // namespace vservo::tracker
