// Choosing the two invariants for a given object (paper §2.1: "the combinations of moments have
// been chosen to minimise the non-linearities"; REFERENCE: choose per object by the conditioning
// of L at the desired pose). No fixed pair is good for every shape — on vservo's test objects the
// best pair has cond(L*) between 3 and 15 while the same pair elsewhere exceeds 100 (docs/math.md)
// — so vservo picks, once, from the desired moments: the pair of rotation invariants whose L*
// has the smallest condition number. Centro-symmetric objects have one sensible choice, s_x, s_y.
#pragma once

#include <cstdint>

#include "vservo/core/feature_interaction.hpp"
#include "vservo/core/normalised_features.hpp"
#include "vservo/core/pseudo_inverse.hpp"
#include "vservo/core/saturation_watch.hpp"

namespace vservo {

template <typename S>
struct InvariantSelection {
  FeatureStatus status = FeatureStatus::vanishing_invariant;  // until a usable pair is found
  FeatureConfig config{};
  S condition_number = S(0);  // of L* with that pair
};

// Rotation-invariant candidates (s_x, s_y turn with the image and would couple ω_z back in).
inline constexpr Invariant kRotationInvariants[] = {Invariant::c1, Invariant::c2, Invariant::c3, Invariant::c4,
                                                   Invariant::c5, Invariant::c6, Invariant::c7, Invariant::c8,
                                                   Invariant::c9, Invariant::c10, Invariant::px, Invariant::py};

// cond(L*) of one feature choice, or the reason it has none. `Moments` is MomentSet (raw moments)
// or NormalisedMoments (the wire's, normalised_features.hpp): the same features either way.
// A pair whose L* cannot be decomposed has no condition number to compare: its SVD did not
// converge, or, in fixed point, a saturation was counted on the way (fixed_point.hpp: the
// saturation stands for the NaN or infinity floating point would give, and a saturated σ makes
// the ratio meaningless: a pair whose row reached the format's range once came out with six equal
// σ and was chosen). Such a pair is refused as non-finite.
template <typename S, template <typename> class Moments>
InvariantSelection<S> desired_conditioning(const Moments<S>& desired, const Plane<S>& desired_plane,
                                           const FeatureConfig& config, const FeatureReference<S>& reference) {
  const std::uint32_t saturations_before = saturations_so_far<S>();
  const auto sample = compute_features_and_interaction(desired, desired_plane, config, reference);
  if (sample.status != FeatureStatus::ok) return {sample.status, config, S(0)};
  const PseudoInverse<S, kFeatureCount, 6> inverse = pseudo_inverse(sample.interaction);
  if (!inverse.converged || saturated_since<S>(saturations_before)) {
    return {FeatureStatus::non_finite_features, config, S(0)};
  }
  return {FeatureStatus::ok, config, inverse.condition_number};
}

// L* is evaluated at the desired moments for the desired plane (the true one if known, else the
// fronto-parallel plane at Z*). Bounded: 66 pairs, each one feature evaluation and one 6×6 SVD.
template <typename S, template <typename> class Moments>
InvariantSelection<S> select_invariants(const Moments<S>& desired, const Plane<S>& desired_plane, S desired_depth,
                                        ObjectSymmetry symmetry) {
  // The reference (a*, α's signature) does not depend on the invariants: one serves every pair.
  const FeatureConfig first_choice = FeatureConfig::for_object(symmetry, desired.kind);
  const auto ref = make_feature_reference(desired, desired_depth, first_choice);
  if (ref.status != FeatureStatus::ok) return {ref.status, first_choice, S(0)};
  if (symmetry == ObjectSymmetry::centro_symmetric) {
    return desired_conditioning(desired, desired_plane, first_choice, ref.reference);
  }
  constexpr int kCandidates = sizeof(kRotationInvariants) / sizeof(kRotationInvariants[0]);
  InvariantSelection<S> best;
  for (int p = 0; p < kCandidates; ++p) {
    for (int q = p + 1; q < kCandidates; ++q) {
      const FeatureConfig config{kRotationInvariants[p], kRotationInvariants[q], AlphaMode::oriented};
      const InvariantSelection<S> candidate = desired_conditioning(desired, desired_plane, config, ref.reference);
      if (candidate.status != FeatureStatus::ok) continue;
      if (best.status != FeatureStatus::ok || candidate.condition_number < best.condition_number) best = candidate;
    }
  }
  return best;
}

}  // namespace vservo
