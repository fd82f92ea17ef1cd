// The moment servo of paper §2 as one object: given the desired moments and Z*, it fixes the
// feature choice (automatic invariant selection or a given pair), s*, L*; then each measured moment
// set gives the features, the error and the velocity v = −λ L̂⁺ (s − s*) with L̂ = L*, L or their
// mean. Pure computation, bounded work, no heap: the controller application calls it per sample.
#pragma once

#include <cmath>
#include <cstdint>

#include "vservo/core/control_law.hpp"
#include "vservo/core/feature_error.hpp"
#include "vservo/core/feature_interaction.hpp"
#include "vservo/core/interaction_model.hpp"
#include "vservo/core/invariant_selection.hpp"
#include "vservo/core/moment_features.hpp"

namespace vservo {

struct MomentServoSettings {
  ObjectSymmetry symmetry = ObjectSymmetry::non_symmetric;
  bool automatic_invariants = true;  // select_invariants; otherwise `first`, `second`
  Invariant first = Invariant::c5;
  Invariant second = Invariant::c7;
  InteractionModel model = InteractionModel::mean;
};

template <typename S>
struct MomentServoStep {
  FeatureStatus feature_status = FeatureStatus::ok;
  ControlCommand<S> command{};  // zero velocity unless features and control law are ok
  FeatureVector<S> error = FeatureVector<S>::Zero();
  S error_norm = S(0);
  bool ok() const { return feature_status == FeatureStatus::ok && command.status == ControlStatus::ok; }
};

template <typename S>
class MomentServo {
 public:
  // Fixes the reference from the desired moments; false (and not ready) when they do not allow it.
  FeatureStatus set_desired(const MomentSet<S>& desired, S desired_depth, const MomentServoSettings& settings) {
    ready_ = false;
    using std::isfinite;
    if (!isfinite(desired_depth) || !(desired_depth > S(0))) return FeatureStatus::non_finite_input;
    plane_ = Plane<S>::fronto_parallel(desired_depth);
    settings_ = settings;
    if (settings.automatic_invariants) {
      const InvariantSelection<S> selection = select_invariants(desired, plane_, desired_depth, settings.symmetry);
      if (selection.status != FeatureStatus::ok) return selection.status;
      config_ = selection.config;
    } else {
      config_ = FeatureConfig::for_object(settings.symmetry, desired.kind);
      config_.first = settings.first;
      config_.second = settings.second;
    }
    const ReferenceResult<S> reference = make_feature_reference(desired, desired_depth, config_);
    if (reference.status != FeatureStatus::ok) return reference.status;
    reference_ = reference.reference;
    const FeatureSample<S> star = compute_features_and_interaction(desired, plane_, config_, reference_);
    if (star.status != FeatureStatus::ok) return star.status;
    desired_features_ = star.s;
    desired_interaction_ = star.interaction;
    kind_ = desired.kind;
    ready_ = true;
    return FeatureStatus::ok;
  }

  bool ready() const { return ready_; }
  const FeatureConfig& config() const { return config_; }
  const FeatureVector<S>& desired_features() const { return desired_features_; }
  const InteractionMatrix<S>& desired_interaction() const { return desired_interaction_; }

  // One control step. The current L uses the plane estimate of the desired pose (1/Z = 1/Z*), as
  // the paper does when the object plane is unknown.
  MomentServoStep<S> step(const MomentSet<S>& current, const ControlLawConfig<S>& law) const {
    MomentServoStep<S> out;
    if (!ready_) {
      out.feature_status = FeatureStatus::non_finite_input;
      return out;
    }
    if (current.kind != kind_) {  // dense against points: the features would not compare
      out.feature_status = FeatureStatus::non_finite_input;
      return out;
    }
    FeatureVector<S> s;
    InteractionMatrix<S> interaction = desired_interaction_;
    if (settings_.model == InteractionModel::desired) {
      const FeatureEvaluation<S> features = compute_features(current, config_, reference_);
      out.feature_status = features.status;
      s = features.s;
    } else {
      const FeatureSample<S> sample = compute_features_and_interaction(current, plane_, config_, reference_);
      out.feature_status = sample.status;
      s = sample.s;
      interaction = select_interaction(settings_.model, desired_interaction_, sample.interaction);
    }
    if (out.feature_status != FeatureStatus::ok) return out;
    out.error = feature_error(s, desired_features_, config_.alpha);
    out.error_norm = out.error.norm();
    out.command = compute_velocity(out.error, interaction, law);
    return out;
  }

 private:
  MomentServoSettings settings_{};
  FeatureConfig config_{};
  FeatureReference<S> reference_{};
  Plane<S> plane_ = Plane<S>::fronto_parallel(S(1));
  FeatureVector<S> desired_features_ = FeatureVector<S>::Zero();
  InteractionMatrix<S> desired_interaction_ = InteractionMatrix<S>::Zero();
  MomentKind kind_ = MomentKind::dense;
  bool ready_ = false;
};

}  // namespace vservo
