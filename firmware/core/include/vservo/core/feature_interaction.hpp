// The interaction matrix of the feature vector by the chain rule, L_f = Σ ∂f/∂m_ij · L_mij
// (Chaumette 2004): every raw moment of order <= 5 is seeded as a Jet whose gradient is its
// interaction row (moment_interaction.hpp), and the feature code of moment_features.hpp runs on
// those Jets. The gradients of the six results are the six rows of L.
#pragma once

#include <array>
#include <limits>

#include "vservo/common/all_finite.hpp"
#include "vservo/common/jet.hpp"
#include "vservo/core/moment_features.hpp"
#include "vservo/core/moment_interaction.hpp"

namespace vservo {

template <typename S>
using MomentJet = Jet<S, 6>;

// Raw moments as Jets carrying their interaction rows for the given plane. Order-6 moments have
// no row (it would need order 7); they are marked with NaN gradients so that any use shows.
template <typename S>
MomentArray<MomentJet<S>> moment_jets(const MomentSet<S>& moments, const Plane<S>& plane) {
  MomentArray<MomentJet<S>> jets{};
  for_each_moment(kMaxMomentOrder, [&](int i, int j, int index) {
    auto& jet = jets[static_cast<std::size_t>(index)];
    jet.a = moments.m[static_cast<std::size_t>(index)];
    if (i + j <= kMaxInteractionOrder) {
      jet.v = moment_interaction_row(moments, i, j, plane).transpose();
    } else {
      jet.v.setConstant(std::numeric_limits<S>::quiet_NaN());
    }
  });
  return jets;
}

template <typename S>
struct FeatureSample {
  FeatureStatus status = FeatureStatus::ok;
  FeatureVector<S> s = FeatureVector<S>::Zero();
  InteractionMatrix<S> interaction = InteractionMatrix<S>::Zero();
};

template <typename S>
bool plane_is_finite(const Plane<S>& plane) {
  using std::isfinite;
  return isfinite(plane.a) && isfinite(plane.b) && isfinite(plane.c);
}

// The features' values and interaction rows from their Jets (the gradient of feature k is row k
// of L); rows that are not finite refuse the sample.
template <typename S>
void take_feature_jets(const std::array<MomentJet<S>, kFeatureCount>& f, FeatureSample<S>& out) {
  for (int k = 0; k < kFeatureCount; ++k) {
    const auto& jet = f[static_cast<std::size_t>(k)];
    out.s(k) = jet.a;
    out.interaction.row(k) = jet.v.transpose();
  }
  if (!all_finite(out.interaction)) out.status = FeatureStatus::non_finite_features;
}

// Features and their interaction matrix at the given moments, for the object plane `plane`
// (the true plane in simulation, the desired plane (0, 0, 1/Z*) when it is unknown).
template <typename S>
FeatureSample<S> compute_features_and_interaction(const MomentSet<S>& moments, const Plane<S>& plane,
                                                  const FeatureConfig& config,
                                                  const FeatureReference<S>& reference) {
  using std::isfinite;
  FeatureSample<S> out;
  out.status = validate_moments(moments);
  if (out.status == FeatureStatus::ok && !plane_is_finite(plane)) out.status = FeatureStatus::non_finite_input;
  if (out.status != FeatureStatus::ok) return out;

  std::array<MomentJet<S>, kFeatureCount> f{};
  out.status = evaluate_features(moment_jets(moments, plane), moments.kind, config, reference, f);
  if (out.status != FeatureStatus::ok) return out;
  take_feature_jets(f, out);
  return out;
}

}  // namespace vservo
