// Explicit instantiations of the core for the scalar types the firmware ships with: every template
// is compiled here under the firmware's flags (-Wdouble-promotion, -fno-exceptions, -fno-rtti), so
// a float build that silently computes in double, or code that needs exceptions, fails the build.
#include "vservo/core/control_law.hpp"
#include "vservo/core/error_rate_estimator.hpp"
#include "vservo/core/feature_error.hpp"
#include "vservo/core/feature_interaction.hpp"
#include "vservo/core/interaction_model.hpp"
#include "vservo/core/invariant_selection.hpp"
#include "vservo/core/moment_features.hpp"
#include "vservo/core/moment_servo.hpp"
#include "vservo/core/normalised_features.hpp"
#include "vservo/core/pose_servo.hpp"
#include "vservo/core/supervisor.hpp"
#include "vservo/fixed/fixed_point.hpp"
#include "vservo/common/point_moments.hpp"
#include "vservo/common/polygon_moments.hpp"
#include "vservo/protocol/normalised_moment_codec.hpp"

namespace vservo {

#define VSERVO_INSTANTIATE_CORE(S)                                                                        \
  template FeatureSample<S> compute_features_and_interaction<S>(const MomentSet<S>&, const Plane<S>&,     \
                                                                const FeatureConfig&,                      \
                                                                const FeatureReference<S>&);               \
  template FeatureEvaluation<S> compute_features<S>(const MomentSet<S>&, const FeatureConfig&,            \
                                                    const FeatureReference<S>&);                           \
  template ReferenceResult<S> make_feature_reference<S>(const MomentSet<S>&, S, const FeatureConfig&);    \
  template ControlCommand<S> compute_velocity<S>(const FeatureVector<S>&, const InteractionMatrix<S>&,    \
                                                 const ControlLawConfig<S>&);                              \
  template ControlCommand<S> compute_velocity<S>(const FeatureVector<S>&, const InteractionMatrix<S>&,    \
                                                 const ControlLawConfig<S>&, const FeatureVector<S>&);     \
  template class ErrorRateEstimator<S>;                                                                     \
  template FeatureVector<S> feature_error<S>(const FeatureVector<S>&, const FeatureVector<S>&, AlphaMode); \
  template InteractionMatrix<S> select_interaction<S>(InteractionModel, const InteractionMatrix<S>&,       \
                                                      const InteractionMatrix<S>&);                        \
  template InvariantSelection<S> select_invariants<S>(const MomentSet<S>&, const Plane<S>&, S, ObjectSymmetry); \
  template MomentSet<S> point_moments<S>(const S*, const S*, std::size_t);                                \
  template MomentSet<S> polygon_moments<S>(const S*, const S*, std::size_t);                                \
  template class MomentServo<S>;                                                                            \
  template PoseFeatures<S> pose_features<S>(const Vector3<S>&, const Vector3<S>&, const Vector3<S>&,        \
                                            const Vector3<S>&);

VSERVO_INSTANTIATE_CORE(double)
VSERVO_INSTANTIATE_CORE(float)

#undef VSERVO_INSTANTIATE_CORE

// The part of the core that runs on the fixed-point scalar (docs/math.md, "Fixed point"): the
// moment sample decoded from the wire straight into Q15.16, the features and their interaction
// rows from those normalised moments, and the control law with its SVD and pseudo-inverse.
template ControlCommand<fixed::Fixed<16>> compute_velocity<fixed::Fixed<16>>(
    const FeatureVector<fixed::Fixed<16>>&, const InteractionMatrix<fixed::Fixed<16>>&,
    const ControlLawConfig<fixed::Fixed<16>>&);
template ControlCommand<fixed::Fixed<16>> compute_velocity<fixed::Fixed<16>>(
    const FeatureVector<fixed::Fixed<16>>&, const InteractionMatrix<fixed::Fixed<16>>&,
    const ControlLawConfig<fixed::Fixed<16>>&, const FeatureVector<fixed::Fixed<16>>&);
template bool protocol::normalised_moments_from_frames<fixed::Fixed<16>>(const protocol::MessageSpec&,
                                                                        const protocol::Payload*,
                                                                        NormalisedMoments<fixed::Fixed<16>>&);
template FeatureSample<fixed::Fixed<16>> compute_features_and_interaction<fixed::Fixed<16>>(
    const NormalisedMoments<fixed::Fixed<16>>&, const Plane<fixed::Fixed<16>>&, const FeatureConfig&,
    const FeatureReference<fixed::Fixed<16>>&);
template ReferenceResult<fixed::Fixed<16>> make_feature_reference<fixed::Fixed<16>>(
    const NormalisedMoments<fixed::Fixed<16>>&, fixed::Fixed<16>, const FeatureConfig&);

}  // namespace vservo
