// The moment servo of paper §2 as one object, with two laws on the same measured moments:
//  - decoupled features (the paper's): given the desired moments and Z*, it fixes the feature
//    choice (automatic invariant selection or a given pair), s*, L*; then each measured moment set
//    gives the features, the error and the velocity v = −λ L̂⁺ (s − s*) with L̂ = L*, L or their mean;
//  - plane pose: the pose of the camera relative to the desired one, estimated from the moments
//    (plane_pose_from_moments.hpp), drives the 2½D law of pose_servo.hpp on the object's centroid
//    point. Its basin is the whole field of view (docs/math.md, "Which moment law").
// Pure computation, bounded work, no heap: the controller application calls it per sample.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>

#include "vservo/fixed/fixed_point.hpp"
#include "vservo/core/control_law.hpp"
#include "vservo/core/exact_invariant_row.hpp"
#include "vservo/core/feature_error.hpp"
#include "vservo/core/feature_interaction.hpp"
#include "vservo/core/interaction_model.hpp"
#include "vservo/core/invariant_selection.hpp"
#include "vservo/core/moment_features.hpp"
#include "vservo/core/normalised_features.hpp"
#include "vservo/core/plane_pose_from_moments.hpp"
#include "vservo/core/pose_servo.hpp"
#include "vservo/core/saturation_watch.hpp"

namespace vservo {

enum class MomentLaw : std::uint8_t {
  decoupled_features,  // s = (xn, yn, an, two invariants, α), v = −λ L̂⁺ (s − s*)
  plane_pose,          // 2½D on the plane's pose from the moments
};

constexpr const char* to_string(MomentLaw law) {
  return law == MomentLaw::plane_pose ? "plane pose" : "decoupled features";
}

struct MomentServoSettings {
  MomentLaw law = MomentLaw::decoupled_features;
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
    if (settings.law == MomentLaw::plane_pose) return set_desired_plane_pose(desired, desired_depth);
    return set_desired_decoupled(desired, desired_depth);
  }

  // The laws offered on the wire's normalised moments (the overloads below): the decoupled one. The
  // plane-pose law fits raw moments through its warped-moment series, which the fixed-point
  // scalar cannot hold (docs/math.md, "The controller in fixed point").
  static constexpr bool offered_on_normalised_moments(MomentLaw law) { return law == MomentLaw::decoupled_features; }

  // The decoupled law on the wire's normalised moments (normalised_features.hpp): the path of the
  // fixed-point scalar, whose raw moments of orders 3 … 6 underflow (docs/math.md, "Fixed point").
  // Asked for another law, the reference is refused (non_finite_input, as for an unusable Z*; the
  // controller tells the two apart by offered_on_normalised_moments).
  FeatureStatus set_desired(const NormalisedMoments<S>& desired, S desired_depth, const MomentServoSettings& settings) {
    ready_ = false;
    using std::isfinite;
    if (!isfinite(desired_depth) || !(desired_depth > S(0))) return FeatureStatus::non_finite_input;
    if (!offered_on_normalised_moments(settings.law)) return FeatureStatus::non_finite_input;
    plane_ = Plane<S>::fronto_parallel(desired_depth);
    settings_ = settings;
    return set_desired_decoupled(desired, desired_depth);
  }

  bool ready() const { return ready_; }
  MomentLaw law() const { return settings_.law; }
  const FeatureConfig& config() const { return config_; }
  const FeatureVector<S>& desired_features() const { return desired_features_; }
  const InteractionMatrix<S>& desired_interaction() const { return desired_interaction_; }

  // One control step. The current L uses the plane estimate of the desired pose (1/Z = 1/Z*), as
  // the paper does when the object plane is unknown.
  // The plane-pose law keeps its last pose as the next start, hence not const.
  MomentServoStep<S> step(const MomentSet<S>& current, const ControlLawConfig<S>& law) {
    MomentServoStep<S> out;
    if (!ready_ || current.kind != kind_) {  // dense against points: the features would not compare
      out.feature_status = FeatureStatus::non_finite_input;
      return out;
    }
    if (settings_.law == MomentLaw::plane_pose) return step_plane_pose(current, law);
    return step_decoupled(current, law);
  }

  // The decoupled law's step on normalised moments. For an exact (fixed-point) scalar a saturation
  // counted since the caller cleared the counter (fixed_point.hpp) stands for the non-finite results
  // floating point would give: during the features they are refused (non_finite_features), during
  // the control law the command is (non_finite_input).
  MomentServoStep<S> step(const NormalisedMoments<S>& current, const ControlLawConfig<S>& law) {
    MomentServoStep<S> out;
    if (!ready_ || current.kind != kind_ || !offered_on_normalised_moments(settings_.law)) {
      out.feature_status = FeatureStatus::non_finite_input;
      return out;
    }
    return step_decoupled(current, law);
  }

 private:
  template <typename Moments>
  FeatureStatus set_desired_decoupled(const Moments& desired, S desired_depth) {
    const MomentServoSettings& settings = settings_;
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
    FeatureSample<S> star = compute_features_and_interaction(desired, plane_, config_, reference_);
    if (star.status != FeatureStatus::ok) return star.status;
    // L* is computed once: in fixed point its invariants' rows exactly (exact_invariant_row.hpp).
    if constexpr (std::numeric_limits<S>::is_exact) take_exact_invariant_rows(jets_of(desired), config_, star);
    desired_features_ = star.s;
    desired_interaction_ = star.interaction;
    cache_desired_inverse();
    svd_start_ = SvdWarmStart<S>{};
    kind_ = desired.kind;
    ready_ = true;
    return FeatureStatus::ok;
  }

  // The moments' Jets, each seeded with its interaction row at the desired plane.
  MomentArray<MomentJet<S>> jets_of(const MomentSet<S>& moments) const { return moment_jets(moments, plane_); }
  MomentArray<MomentJet<S>> jets_of(const NormalisedMoments<S>& n) const { return normalised_moment_jets(n, plane_); }

  // ‖e‖. In fixed point the squares of errors below √ulp (0.004 in Q15.16) round to zero, and so
  // would a converged norm: the vector is first scaled by its largest entry.
  static S error_norm(const FeatureVector<S>& e) {
    if constexpr (std::numeric_limits<S>::is_exact) {
      const S largest = e.cwiseAbs().maxCoeff();
      if (largest == S(0)) return S(0);
      return largest * (e / largest).norm();
    } else {
      return e.norm();
    }
  }

  // L*'s pseudo-inverse, for L̂ = L*: computed once here rather than by an SVD every step. Kept only
  // when L* is finite and its SVD saturated nothing (a saturation is the per-step refusal, which
  // the step then meets again by taking L* itself).
  void cache_desired_inverse() {
    desired_inverse_cached_ = false;
    if (!desired_interaction_.allFinite()) return;
    const std::uint32_t before = saturations_so_far<S>();
    desired_inverse_ = pseudo_inverse(desired_interaction_);
    desired_inverse_cached_ = !saturated_since<S>(before);
  }

  // L̂ = L* from its cached inverse; an L̂ that moves with the pose (L, ½(L + L*)) by an SVD
  // started from the previous step's.
  ControlCommand<S> command(const FeatureVector<S>& error, const InteractionMatrix<S>& interaction,
                            const ControlLawConfig<S>& law) {
    if (settings_.model == InteractionModel::desired) {
      if (desired_inverse_cached_) return compute_velocity(error, desired_inverse_, law);
      return compute_velocity(error, interaction, law);
    }
    return compute_velocity(error, interaction, law, svd_start_);
  }

  // Since the caller cleared the counter, before the step.
  static bool saturated() { return saturations_so_far<S>() != 0; }

  template <typename Moments>
  MomentServoStep<S> step_decoupled(const Moments& current, const ControlLawConfig<S>& law) {
    MomentServoStep<S> out;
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
    if (out.feature_status == FeatureStatus::ok && saturated()) out.feature_status = FeatureStatus::non_finite_features;
    if (out.feature_status != FeatureStatus::ok) return out;
    out.error = feature_error(s, desired_features_, config_.alpha);
    out.error_norm = error_norm(out.error);
    out.command = command(out.error, interaction, law);
    if (out.command.status == ControlStatus::ok && saturated()) {
      out.command = ControlCommand<S>{};
      out.command.status = ControlStatus::non_finite_input;
    }
    return out;
  }

  // The object's reference point is its desired centroid on the plane, P* = Z* (xg*, yg*, 1): the
  // 2½D law moves its image on a straight line, which keeps the object in view.
  FeatureStatus set_desired_plane_pose(const MomentSet<S>& desired, S desired_depth) {
    const bool centro_symmetric = settings_.symmetry == ObjectSymmetry::centro_symmetric;
    const FeatureStatus status = plane_pose_.set_desired(desired, centro_symmetric);
    if (status != FeatureStatus::ok) return status;
    // The centring step's features: xn, yn, an of the decoupled set (any invariant pair will do,
    // their rows are not used).
    config_ = FeatureConfig::for_object(settings_.symmetry, desired.kind);
    const ReferenceResult<S> reference = make_feature_reference(desired, desired_depth, config_);
    if (reference.status != FeatureStatus::ok) return reference.status;
    reference_ = reference.reference;
    const FeatureEvaluation<S> star = compute_features(desired, config_, reference_);
    if (star.status != FeatureStatus::ok) return star.status;
    desired_features_ = star.s;
    centring_steps_ = 0;
    reference_point_ << desired_depth * desired(1, 0) / desired(0, 0), desired_depth * desired(0, 1) / desired(0, 0),
        desired_depth;
    desired_depth_ = desired_depth;
    kind_ = desired.kind;
    ready_ = true;
    return FeatureStatus::ok;
  }

  MomentServoStep<S> step_plane_pose(const MomentSet<S>& current, const ControlLawConfig<S>& law) {
    MomentServoStep<S> out;
    const PlanePoseEstimate<S> estimate = plane_pose_.estimate(current);
    if (estimate.status == FeatureStatus::unexplained_moments && centring_steps_ < kMaxCentringSteps) {
      ++centring_steps_;
      return centring_step(current, law);
    }
    out.feature_status = estimate.status;
    if (estimate.status != FeatureStatus::ok) return out;
    centring_steps_ = 0;
    // cMo = cMc* · c*Mo with c*Mo = (I, P*).
    const Vector3<S> translation = estimate.rotation * reference_point_ + desired_depth_ * estimate.scaled_translation;
    const PoseFeatures<S> f =
        pose_features(translation, theta_u(estimate.rotation), reference_point_, Vector3<S>::Zero().eval());
    if (!f.valid) {
      out.feature_status = FeatureStatus::non_finite_features;
      return out;
    }
    out.error = f.error;
    out.error_norm = f.error.norm();
    out.command = compute_velocity(f.error, f.interaction, law);
    return out;
  }

  // When no pose explains the moments — the object partly out of the image, as at the start of
  // paper §2.2.2 — a translation brings its centroid to the desired image point at the desired area:
  // the rows of xn, yn, an (paper eq. 5–7) with the rotation held, [L_xyn; 0 I] v = −λ (e_xyn, 0).
  // For at most kMaxCentringSteps images in a row (2 s at 50 Hz): an object that no pose explains
  // for longer (another object, a lasting occlusion) is refused.
  static constexpr int kMaxCentringSteps = 100;

  MomentServoStep<S> centring_step(const MomentSet<S>& current, const ControlLawConfig<S>& law) {
    MomentServoStep<S> out;
    const FeatureSample<S> sample = compute_features_and_interaction(current, plane_, config_, reference_);
    out.feature_status = sample.status;
    if (sample.status != FeatureStatus::ok) return out;
    InteractionMatrix<S> interaction = InteractionMatrix<S>::Zero();
    interaction.template topRows<3>() = sample.interaction.template topRows<3>();
    interaction.template bottomRightCorner<3, 3>().setIdentity();
    out.error.template head<3>() = sample.s.template head<3>() - desired_features_.template head<3>();
    out.error_norm = out.error.norm();
    out.command = compute_velocity(out.error, interaction, law);
    return out;
  }

  MomentServoSettings settings_{};
  int centring_steps_ = 0;
  PlanePoseFromMoments<S> plane_pose_{};
  Vector3<S> reference_point_ = Vector3<S>::Zero();
  S desired_depth_ = S(1);
  FeatureConfig config_{};
  FeatureReference<S> reference_{};
  Plane<S> plane_ = Plane<S>::fronto_parallel(S(1));
  FeatureVector<S> desired_features_ = FeatureVector<S>::Zero();
  InteractionMatrix<S> desired_interaction_ = InteractionMatrix<S>::Zero();
  PseudoInverse<S, kFeatureCount, 6> desired_inverse_{};
  bool desired_inverse_cached_ = false;
  SvdWarmStart<S> svd_start_{};  // the last L̂'s V (command())
  MomentKind kind_ = MomentKind::dense;
  bool ready_ = false;
};

}  // namespace vservo
