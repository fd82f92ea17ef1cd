// The control law of paper eq. 1: v = −λ L̂⁺ (s − s*), then saturated (velocity_saturation.hpp).
// With an estimate ê_t of the error's own rate ∂e/∂t (a moving object, error_rate_estimator.hpp)
// the feed-forward form v = −L̂⁺ (λ e + ê_t) (Chaumette & Hutchinson, IEEE RAM 13(4), 2006, "target
// tracking") cancels the steady tracking error ∂e/∂t / λ of the plain law (docs/math.md, "Motion
// compensation"); the saturation applies to the sum.
// L̂ is refused when it is rank-deficient or worse conditioned than the configured bound: a
// visual servo that inverts a near-singular matrix commands velocities no arm should follow.
// Every failure gives a zero velocity with the reason.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>

#include "vservo/common/all_finite.hpp"
#include "vservo/core/adaptive_gain.hpp"
#include "vservo/core/column_kernels.hpp"
#include "vservo/core/feature_set.hpp"
#include "vservo/core/pseudo_inverse.hpp"
#include "vservo/core/velocity_saturation.hpp"

namespace vservo {

enum class ControlStatus : std::uint8_t {
  ok,
  invalid_config,     // gain or limits out of range
  non_finite_input,   // NaN or infinity in the error or in L̂
  rank_deficient,     // rank(L̂) < 6
  ill_conditioned,    // cond(L̂) above the bound
  svd_not_converged,  // Jacobi sweeps exhausted (never seen for finite 6×6 input)
};

constexpr const char* to_string(ControlStatus status) {
  switch (status) {
    case ControlStatus::ok: return "ok";
    case ControlStatus::invalid_config: return "invalid gain or limits";
    case ControlStatus::non_finite_input: return "non-finite error or interaction matrix";
    case ControlStatus::rank_deficient: return "interaction matrix rank-deficient";
    case ControlStatus::ill_conditioned: return "interaction matrix ill-conditioned";
    case ControlStatus::svd_not_converged: return "SVD did not converge";
  }
  return "unknown";
}

template <typename S>
struct ControlLawConfig {
  AdaptiveGain<S> gain = AdaptiveGain<S>::constant(S(0.5));
  VelocityLimits<S> limits{};
  S max_condition_number = S(1e3);
};

template <typename S>
struct ControlCommand {
  ControlStatus status = ControlStatus::ok;
  Twist<S> velocity = Twist<S>::Zero();  // camera twist (v, ω) in the camera frame, m/s and rad/s
  S gain = S(0);
  S condition_number = S(0);
  int rank = 0;
  S saturation_scale = S(1);
};

namespace detail {

// The refusals of L̂ from its decomposition (convergence, rank, condition), ok when none.
template <typename S>
ControlStatus decomposition_status(bool converged, int rank, const S& condition_number,
                                   const ControlLawConfig<S>& config) {
  if (!converged) return ControlStatus::svd_not_converged;
  if (rank < 6) return ControlStatus::rank_deficient;
  if (!(condition_number <= config.max_condition_number)) return ControlStatus::ill_conditioned;
  return ControlStatus::ok;
}

// The refusals of L̂ from its pseudo-inverse (rank, condition, convergence), else the velocity.
template <typename S>
ControlCommand<S> velocity_from_inverse(const FeatureVector<S>& error, const PseudoInverse<S, kFeatureCount, 6>& inverse,
                                        const ControlLawConfig<S>& config, const FeatureVector<S>& error_rate) {
  ControlCommand<S> out;
  out.condition_number = inverse.condition_number;
  out.rank = inverse.rank;
  out.status = decomposition_status(inverse.converged, inverse.rank, inverse.condition_number, config);
  if (out.status != ControlStatus::ok) return out;
  out.gain = config.gain.value(error.cwiseAbs().maxCoeff());
  // The feedback term alone first, so that ê_t = 0 gives the plain law's velocity to the bit.
  const Twist<S> feedback = scaled_matrix_product(S(-out.gain), inverse.matrix, error);
  // Without a rate (every law but the feed-forward one) the second term is L̂⁺ · 0 = 0 exactly.
  const bool without_rate = (error_rate.array() == S(0)).all();
  const Twist<S> raw = without_rate ? feedback : Twist<S>(feedback - matrix_product(inverse.matrix, error_rate));
  const SaturatedTwist<S> limited = saturate_velocity(raw, config.limits);
  out.velocity = limited.velocity;
  out.saturation_scale = limited.scale;
  return out;
}

// The largest k that keeps 2^k · largest below 1 and 2^k within an eighth of the scalar's range
// (Q11.20: k ≤ 8, Q15.16: 12; 0 for largest = 0), as the moments' per-order scaling does
// (moment_features.hpp): the exponent that brings a small vector of that largest entry towards unit
// size, by ldexp (exact), and keeps 2^k L̂⁺ e inside the range wherever L̂⁺ e is inside 2^−k of it.
template <typename S>
int unit_exponent(const S& largest) {
  const S largest_factor = std::numeric_limits<S>::max() / S(8);
  int k = 0;
  S scaled = largest;
  for (S factor = S(1); k < 30 && scaled > S(0) && scaled * S(2) < S(1) && factor < largest_factor; ++k) {
    scaled = scaled * S(2);
    factor = factor * S(2);
  }
  return k;
}

// The same refusals and the plain law from L̂'s factors W = U Σ, σ, V, without L̂⁺:
// L̂⁺ e = V Σ⁻¹ Uᵀ e = V z with z_k = W_kᵀ e / σ_k² (rank 6, every σ_k > 0): a dot product and two
// divisions per singular value where L̂⁺ costs 36 divisions for U and 216 products: the fixed-point
// law's. There rounding is absolute, so e is first scaled by a power of two towards unit size
// (exact, undone at the end): the dot products and divisions then keep their resolution however
// small the error has become.
template <typename S>
ControlCommand<S> velocity_from_factors(const FeatureVector<S>& error,
                                        const JacobiFactors<S, kFeatureCount, 6>& factors,
                                        const ControlLawConfig<S>& config) {
  ControlCommand<S> out;
  out.condition_number = condition_number(factors.sigma);
  out.rank = numerical_rank(factors.sigma, default_pseudo_inverse_tolerance<S, kFeatureCount, 6>());
  out.status = decomposition_status(factors.converged, out.rank, out.condition_number, config);
  if (out.status != ControlStatus::ok) return out;
  const S largest = error.cwiseAbs().maxCoeff();
  out.gain = config.gain.value(largest);
  using std::ldexp;
  const int exponent = unit_exponent(largest);
  const FeatureVector<S> scaled_error = error.unaryExpr([exponent](const S& x) { return ldexp(x, exponent); });
  Twist<S> z;
  for (int k = 0; k < 6; ++k) z(k) = column_dot(factors.w, k, scaled_error, 0) / factors.sigma(k) / factors.sigma(k);
  const Twist<S> scaled_step = matrix_product(factors.v, z) * S(-out.gain);  // −λ 2^k L̂⁺ e
  const Twist<S> raw = scaled_step.unaryExpr([exponent](const S& x) { return ldexp(x, -exponent); });
  const SaturatedTwist<S> limited = saturate_velocity(raw, config.limits);
  out.velocity = limited.velocity;
  out.saturation_scale = limited.scale;
  return out;
}

template <typename S>
bool valid_config(const ControlLawConfig<S>& config) {
  return config.gain.valid() && config.limits.valid() && config.max_condition_number >= S(1);
}

// The refusals every form of the law makes before it looks at L̂: a configuration it cannot use,
// then any input that is not finite (ok when neither).
template <typename S, typename... Inputs>
ControlStatus input_status(const ControlLawConfig<S>& config, const Inputs&... inputs) {
  if (!valid_config(config)) return ControlStatus::invalid_config;
  if (!(all_finite(inputs) && ...)) return ControlStatus::non_finite_input;
  return ControlStatus::ok;
}

}  // namespace detail

template <typename S>
ControlCommand<S> compute_velocity(const FeatureVector<S>& error, const InteractionMatrix<S>& interaction,
                                   const ControlLawConfig<S>& config, const FeatureVector<S>& error_rate) {
  ControlCommand<S> out;
  out.status = detail::input_status(config, error, interaction, error_rate);
  if (out.status != ControlStatus::ok) return out;
  return detail::velocity_from_inverse(error, pseudo_inverse(interaction), config, error_rate);
}

// What one step of the warm-started law leaves for the next: the last L̂'s right singular vectors
// and the steps whose rotations they carry since they were last made orthonormal.
template <typename S>
struct SvdWarmStart {
  Eigen::Matrix<S, 6, 6> v = Eigen::Matrix<S, 6, 6>::Identity();
  int steps_carried = 0;
};

// Every this many steps the warm start is made orthonormal (Gram–Schmidt) before it is used; the
// steps between take it as it is (jacobi_factors_carried): their velocities do not see its drift,
// and their singular values see only the rounding of the rotations since (in Q11.20 along a servo
// VᵀV − I within 17 ulp and the condition number within 4 · 10⁻⁵ of the cold law's, fixed_core_test),
// where the condition bound it is compared with is of the order of 10³. In fixed point the
// Gram–Schmidt is 10.8 k instructions of the M3's step (docs/benchmarks.md, "Where a step goes").
inline constexpr int kWarmStartOrthonormalisePeriod = 16;

// The plain law with L̂'s SVD started from the last step's (jacobi_factors' warm start), for an L̂
// that changes a little every step (L at the current pose): the refusals and, to the rounding of
// the rotations (and in fixed point of L̂⁺ e taken through the factors), the velocity of
// compute_velocity(error, interaction, config) in a fraction of its sweeps. `start` becomes this
// L̂'s right singular vectors, the next step's start (the identity again after an SVD that did not
// converge).
template <typename S>
ControlCommand<S> compute_velocity(const FeatureVector<S>& error, const InteractionMatrix<S>& interaction,
                                   const ControlLawConfig<S>& config, SvdWarmStart<S>& start) {
  ControlCommand<S> out;
  out.status = detail::input_status(config, error, interaction);
  if (out.status != ControlStatus::ok) return out;
  const bool orthonormalise = start.steps_carried >= kWarmStartOrthonormalisePeriod;
  const JacobiFactors<S, kFeatureCount, 6> factors =
      orthonormalise ? jacobi_factors(interaction, start.v) : jacobi_factors_carried(interaction, start.v);
  if (factors.converged) {
    start.v = factors.v;
    start.steps_carried = orthonormalise ? 1 : start.steps_carried + 1;
  } else {
    start = SvdWarmStart<S>{};
  }
  if constexpr (std::numeric_limits<S>::is_exact) {
    return detail::velocity_from_factors(error, factors, config);
  } else {
    // Floating point keeps L̂⁺ and its vectorised products (the FPU cores have the time).
    const PseudoInverse<S, kFeatureCount, 6> inverse = pseudo_inverse_of(detail::with_left_singular_vectors(factors));
    return detail::velocity_from_inverse(error, inverse, config, FeatureVector<S>::Zero().eval());
  }
}

// The law on a pseudo-inverse computed once, for a constant L̂ (L*): the refusals and the velocity
// of compute_velocity on that L̂, bit for bit, without its SVD every step.
template <typename S>
ControlCommand<S> compute_velocity(const FeatureVector<S>& error, const PseudoInverse<S, kFeatureCount, 6>& inverse,
                                   const ControlLawConfig<S>& config, const FeatureVector<S>& error_rate) {
  ControlCommand<S> out;
  out.status = detail::input_status(config, error, inverse.matrix, error_rate);
  if (out.status != ControlStatus::ok) return out;
  return detail::velocity_from_inverse(error, inverse, config, error_rate);
}

// The plain law, v = −λ L̂⁺ e (no feed-forward).
template <typename S>
ControlCommand<S> compute_velocity(const FeatureVector<S>& error, const InteractionMatrix<S>& interaction,
                                   const ControlLawConfig<S>& config) {
  return compute_velocity(error, interaction, config, FeatureVector<S>::Zero().eval());
}
template <typename S>
ControlCommand<S> compute_velocity(const FeatureVector<S>& error, const PseudoInverse<S, kFeatureCount, 6>& inverse,
                                   const ControlLawConfig<S>& config) {
  return compute_velocity(error, inverse, config, FeatureVector<S>::Zero().eval());
}

}  // namespace vservo
