// The pose of the camera relative to its desired pose, from the image moments of a planar object
// alone (docs/math.md, "The plane's pose from its moments").
//
// The desired image shows the object plane fronto-parallel at depth Z* (the paper's assumption for
// the moment servo). The current image of that plane is the desired one through the homography
//
//   H ∝ cRc* + τ e3ᵀ,        τ = ct_c* / Z*
//
// (Malis et al. 1999, with the plane normal n* = e3), six parameters: θu of cRc* and τ. They are
// found by least squares on the moments of orders 0 … 4 the warp predicts (warped_moments.hpp)
// against the measured ones, both in centred, scaled frames; Levenberg–Marquardt on derivatives
// by Jets. Unlike the decoupled features' invariants, the estimate needs no linearisation about the
// goal: its only error is the series' truncation, a bias of up to a few 1e-2 rad at 45° of tilt
// that vanishes as the camera nears the desired pose (the warp there is affine), which is what
// lets the 2½D law that uses it converge, exactly, from wherever the object is in view.
//
// The first image after set_desired is solved globally: an affine start from the second moments
// (Σ = A Σ* Aᵀ fixes A up to a rotation) swept over 24 rotations, each lifted to the two poses of
// which it is the scaled orthographic image and refined as a pose, the best kept. Later images
// start from the previous pose.
// Bounded work, no heap.
#pragma once

#include <array>
#include <cmath>
#include <limits>

#include <Eigen/Core>

#include "vservo/common/jet.hpp"
#include "vservo/common/moment_set.hpp"
#include "vservo/common/se3.hpp"
#include "vservo/common/warped_moments.hpp"
#include "vservo/common/centred_moments.hpp"
#include "vservo/core/feature_set.hpp"
#include "vservo/core/orientation.hpp"

namespace vservo {

template <typename S>
struct PlanePoseEstimate {
  FeatureStatus status = FeatureStatus::non_finite_input;
  Eigen::Matrix<S, 3, 3> rotation = Eigen::Matrix<S, 3, 3>::Identity();  // cRc*
  Eigen::Matrix<S, 3, 1> scaled_translation = Eigen::Matrix<S, 3, 1>::Zero();  // τ = ct_c* / Z*
  S residual = S(0);  // weighted sum of squared moment errors at the estimate
  int iterations = 0;  // Levenberg–Marquardt steps, of every start for a global estimate
  bool global = false;  // solved from scratch (the first image) rather than from the last pose
};

// A centred, scaled image frame x' = (x − x0)/r.
template <typename S>
struct MomentFrame {
  S x0 = S(0);
  S y0 = S(0);
  S r = S(1);

  // Homogeneous matrix of the frame change.
  Eigen::Matrix<S, 3, 3> matrix() const {
    Eigen::Matrix<S, 3, 3> a;
    a << S(1) / r, S(0), -x0 / r, S(0), S(1) / r, -y0 / r, S(0), S(0), S(1);
    return a;
  }
  Eigen::Matrix<S, 3, 3> inverse_matrix() const {
    Eigen::Matrix<S, 3, 3> a;
    a << r, S(0), x0, S(0), r, y0, S(0), S(0), S(1);
    return a;
  }
};

template <typename S>
class PlanePoseFromMoments {
 public:
  static constexpr int kSweep = 24;          // rotations tried by the global start
  static constexpr int kGlobalIterations = 30;
  static constexpr std::size_t kRefinedAgain = 3;  // the global start's best, refined once more
  static constexpr int kTrackingIterations = 20;
  // Damping of the first step: a start from the affine sweep may be far from the pose; the last
  // image's pose is near, and this problem is ill-conditioned (a tilt and a translation across it
  // move the low orders alike), where damping of 1e-3 held each warm start for ten iterations on
  // a plateau before it fell to the floor.
  static constexpr S kGlobalDamping = S(1e-3);
  static constexpr S kMinDamping = S(4e-9);
  static constexpr S kGaussNewtonDamping = S(1e-6);
  // An accepted step below this (rad, or τ in units of Z*: 1 µm at 1 m) ends the refinement: the
  // series' own bias is above it, and so is float's resolution of the pose (its 100 ε).
  static constexpr S kStepTolerance =
      std::numeric_limits<S>::epsilon() * S(100) > S(1e-6) ? std::numeric_limits<S>::epsilon() * S(100) : S(1e-6);
  // Above this weighted residual no pose explains the moments (another object, an occlusion).
  // Converged fits of rendered images stay below 1e-4.
  static constexpr S kMaxResidual = S(1e-2);

  // A centro-symmetric object's moments are explained as well by the pose turned by π about the
  // plane normal through its centroid, and both show the desired image: with `centro_symmetric`
  // the estimate is the one of the two nearer the desired pose; without it such an object is
  // refused, by the criterion of the decoupled law's oriented α.
  FeatureStatus set_desired(const MomentSet<S>& desired, bool centro_symmetric = false) {
    ready_ = false;
    has_previous_ = false;
    centro_symmetric_ = centro_symmetric;
    const FeatureStatus status = centroid_frame(desired, desired_frame_);
    if (status != FeatureStatus::ok) return status;
    const MomentArray<S> mu_all = centred_moments(desired.m, kMaxInteractionOrder);
    const OrientationSignature<S> signature = orientation_signature(mu_all, desired.m[0], principal_axis_angle(mu_all));
    if (!centro_symmetric && !(signature_norm(signature) > kMinSignature<S>)) return FeatureStatus::ambiguous_orientation;
    // The desired centroid in the plane's scaled coordinates, (xg*, yg*): the half-turn's axis.
    centroid_x_ = desired(1, 0) / desired(0, 0);
    centroid_y_ = desired(0, 1) / desired(0, 0);
    desired_ = moments_in_frame(desired, desired_frame_.x0, desired_frame_.y0, desired_frame_.r);
    set_weights();
    ready_ = true;
    return FeatureStatus::ok;
  }

  // Forget the last pose: the next estimate is global.
  void restart() { has_previous_ = false; }

  PlanePoseEstimate<S> estimate(const MomentSet<S>& current) {
    PlanePoseEstimate<S> out;
    if (!ready_ || current.kind != desired_.kind) return out;
    MomentFrame<S> frame;
    out.status = centroid_frame(current, frame);
    if (out.status != FeatureStatus::ok) return out;
    const MomentSet<S> measured = moments_in_frame(current, frame.x0, frame.y0, frame.r);
    PoseParameters p{};
    S cost = std::numeric_limits<S>::max();
    if (has_previous_) {
      p = refine<6>(previous_, cost, out.iterations, kTrackingIterations, kMinDamping, PoseWarp{this, &frame}, measured);
    } else {
      out.global = true;
      p = global_start(frame, measured, cost, out.iterations);
      if (centro_symmetric_) p = nearer_of_the_half_turn_twins(p);
    }
    using std::isfinite;
    if (!isfinite(cost)) {
      out.status = FeatureStatus::non_finite_features;
      return out;
    }
    out.residual = cost;
    if (!(cost <= kMaxResidual)) {
      out.status = FeatureStatus::unexplained_moments;
      has_previous_ = false;
      return out;
    }
    out.rotation = rotation_of(p);
    out.scaled_translation << p[0], p[1], p[2];
    previous_ = p;
    has_previous_ = true;
    out.status = FeatureStatus::ok;
    return out;
  }

 private:
  template <int N>
  using Parameters = std::array<S, static_cast<std::size_t>(N)>;
  using PoseParameters = Parameters<6>;  // τ, θu

  // The warp of a pose in the frames, for refine: one type for every caller, so that the
  // Levenberg–Marquardt loop is compiled once (its Jet code is most of the estimator's flash).
  struct PoseWarp {
    const PlanePoseFromMoments* self;
    const MomentFrame<S>* frame;
    template <typename T>
    HomographyEntries<T> operator()(const std::array<T, 6>& q) const {
      return self->warp_of_pose(q, *frame);
    }
  };

  static FeatureStatus centroid_frame(const MomentSet<S>& m, MomentFrame<S>& frame) {
    using std::isfinite;
    using std::sqrt;
    for (const S& v : m.m) {
      if (!isfinite(v)) return FeatureStatus::non_finite_input;
    }
    const S m00 = m(0, 0);
    if (!(m00 > S(0))) return FeatureStatus::empty_region;
    frame.x0 = m(1, 0) / m00;
    frame.y0 = m(0, 1) / m00;
    const S spread = (m(2, 0) + m(0, 2)) / m00 - frame.x0 * frame.x0 - frame.y0 * frame.y0;
    if (!(spread > S(0))) return FeatureStatus::degenerate_spread;
    // Dense: the scale of the area; points: of the spread (m00 counts points, not area).
    frame.r = m.kind == MomentKind::dense ? sqrt(m00) : sqrt(spread);
    return isfinite(frame.r) && frame.r > S(0) ? FeatureStatus::ok : FeatureStatus::non_finite_input;
  }

  // Each order weighs the same: 1/rms of the desired moments of that order (orders 0 and 1,
  // normalised to 1 and 0 by the frames, weigh 1). An order whose desired moments nearly vanish
  // (the odd ones of a centro-symmetric object) weighs as if its rms were 1e-2 of order 2's: its
  // residuals still count, without rounding noise amplified a millionfold.
  void set_weights() {
    const S floor = S(1e-2) * order_rms(2) > S(1e-6) ? S(1e-2) * order_rms(2) : S(1e-6);
    for (int n = 0; n <= kWarpedOrder; ++n) {
      const S r = order_rms(n);
      const S w = n < 2 ? S(1) : S(1) / (r > floor ? r : floor);
      for (int j = 0; j <= n; ++j) weights_[static_cast<std::size_t>(moment_index(n - j, j))] = w;
    }
  }

  // The rms of the desired moments of order n (in the desired frame).
  S order_rms(int n) const {
    using std::sqrt;
    S sum_squares = S(0);
    for (int j = 0; j <= n; ++j) sum_squares += desired_(n - j, j) * desired_(n - j, j);
    return sqrt(sum_squares / S(n + 1));
  }

  // H in the two frames, A_c (R + τ e3ᵀ) A_d⁻¹, scaled to H(2, 2) = 1; T is S or a Jet.
  template <typename T>
  HomographyEntries<T> warp_of_pose(const std::array<T, 6>& p, const MomentFrame<S>& frame) const {
    Eigen::Matrix<T, 3, 3> h = rodrigues(p[3], p[4], p[5]);
    h(0, 2) += p[0];
    h(1, 2) += p[1];
    h(2, 2) += p[2];
    const Eigen::Matrix<T, 3, 3> framed =
        frame.matrix().template cast<T>() * h * desired_frame_.inverse_matrix().template cast<T>();
    HomographyEntries<T> entries;
    for (int k = 0; k < 8; ++k) entries[static_cast<std::size_t>(k)] = framed(k / 3, k % 3) / framed(2, 2);
    return entries;
  }

  template <typename T>
  static Eigen::Matrix<T, 3, 3> rodrigues(const T& wx, const T& wy, const T& wz) {
    using std::cos;
    using std::sin;
    using std::sqrt;
    const T theta2 = wx * wx + wy * wy + wz * wz;
    Eigen::Matrix<T, 3, 3> k;
    k << T(0), -wz, wy, wz, T(0), -wx, -wy, wx, T(0);
    T a;  // sin θ / θ
    T b;  // (1 − cos θ) / θ²
    if (value_of(theta2) < S(1e-8)) {
      a = T(1) - theta2 / S(6);
      b = T(0.5) - theta2 / S(24);
    } else {
      const T theta = sqrt(theta2);
      a = sin(theta) / theta;
      b = (T(1) - cos(theta)) / theta2;
    }
    return Eigen::Matrix<T, 3, 3>::Identity() + a * k + b * (k * k);
  }

  static Eigen::Matrix<S, 3, 3> rotation_of(const PoseParameters& p) { return rodrigues(p[3], p[4], p[5]); }

  // Weighted residuals r and their Jacobian for parameters p under the warp `warp`.
  template <int N, typename Warp>
  S residuals(const Parameters<N>& p, const Warp& warp, const MomentSet<S>& measured,
              Eigen::Matrix<S, kWarpedMomentCount, 1>& r, Eigen::Matrix<S, kWarpedMomentCount, N>& jacobian) const {
    using J = Jet<S, N>;
    std::array<J, static_cast<std::size_t>(N)> seeded;
    for (int k = 0; k < N; ++k) {
      seeded[static_cast<std::size_t>(k)] = J(p[static_cast<std::size_t>(k)]);
      seeded[static_cast<std::size_t>(k)].v[k] = S(1);
    }
    const auto predicted = warped_moments(warp(seeded), desired_);
    S cost = S(0);
    for_each_moment(kWarpedOrder, [&](int i, int j, int index) {
      const auto u = static_cast<std::size_t>(index);
      r(index) = weights_[u] * (predicted[u].a - measured(i, j));
      jacobian.row(index) = weights_[u] * predicted[u].v.transpose();
      cost += r(index) * r(index);
    });
    return cost;
  }

  // The weighted cost alone (no Jets: a seventh of the work), for trial steps, most of which are
  // either rejected or the last.
  template <int N, typename Warp>
  S cost_at(const Parameters<N>& p, const Warp& warp, const MomentSet<S>& measured) const {
    const auto predicted = warped_moments(warp(p), desired_);
    S cost = S(0);
    for_each_moment(kWarpedOrder, [&](int i, int j, int index) {
      const auto u = static_cast<std::size_t>(index);
      const S r = weights_[u] * (predicted[u] - measured(i, j));
      cost += r * r;
    });
    return cost;
  }

  // Levenberg–Marquardt (Marquardt's diagonal scaling), at most `max_iterations` accepted steps,
  // the first tried with `damping`.
  template <int N, typename Warp>
  Parameters<N> refine(Parameters<N> p, S& cost, int& iterations, int max_iterations, S damping, const Warp& warp,
                       const MomentSet<S>& measured) const {
    using std::isfinite;
    Eigen::Matrix<S, kWarpedMomentCount, 1> r;
    Eigen::Matrix<S, kWarpedMomentCount, N> jacobian;
    cost = residuals<N>(p, warp, measured, r, jacobian);
    for (iterations = 0; iterations < max_iterations && isfinite(cost); ++iterations) {
      // Coefficient-wise products: Eigen's blocked product of these sizes would take its workspace
      // from the heap.
      const Eigen::Matrix<S, N, N> normal = jacobian.transpose().lazyProduct(jacobian);
      const Eigen::Matrix<S, N, 1> gradient = jacobian.transpose().lazyProduct(r);
      bool accepted = false;
      for (int attempt = 0; attempt < 10 && !accepted; ++attempt) {
        Eigen::Matrix<S, N, N> damped = normal;
        damped.diagonal() += damping * (normal.diagonal().array() + S(1e-9)).matrix();
        const Eigen::Matrix<S, N, 1> step = -damped.ldlt().solve(gradient);
        Parameters<N> trial = p;
        for (int k = 0; k < N; ++k) trial[static_cast<std::size_t>(k)] += step(k);
        const S trial_cost = cost_at<N>(trial, warp, measured);
        // A nearly Gauss–Newton step (under heavy damping a step is short because damped) below
        // what the pose is known to: converged, whether or not rounding let it lower the cost.
        const bool short_step =
            damping <= kGaussNewtonDamping && step.template lpNorm<Eigen::Infinity>() < kStepTolerance;
        if (!(isfinite(trial_cost) && trial_cost < cost)) {
          if (short_step) return p;
          damping *= S(4);  // a rejected step: more damping
          continue;
        }
        // Converged too: a gain in cost negligible relative to it (the converged costs, 1e-12 …
        // 1e-4, are far below 1, where an absolute test in float would stop after the first step).
        const bool negligible = cost - trial_cost <= std::numeric_limits<S>::epsilon() * S(100) * cost;
        p = trial;
        cost = trial_cost;
        if (short_step || negligible) return p;
        cost = residuals<N>(p, warp, measured, r, jacobian);
        accepted = true;
        // An accepted step: a third of the damping (the next attempt starts from it), at least the floor.
        damping = damping / S(3) > kMinDamping ? damping / S(3) : kMinDamping;
      }
      if (!accepted) break;
    }
    return p;
  }

  // The first image: affine starts swept over the rotation, each lifted to the two poses whose
  // scaled orthographic image it is, refined as a pose; the few best are refined once more from
  // fresh damping (a start whose damping grew on its way in can stall short of its minimum; the
  // arrow shape's seeded views in plane_pose_from_moments_test need it), and the best is kept. (Six parameters only: the Jets and the stack of
  // an eight-parameter fit of H would not fit the Cortex-M budgets.)
  PoseParameters global_start(const MomentFrame<S>& frame, const MomentSet<S>& measured, S& cost,
                              int& iterations) const {
    const Eigen::Matrix<S, 2, 2> desired_inverse_root = inverse_root(second_moments(desired_));
    const Eigen::Matrix<S, 2, 2> current_root = root(second_moments(measured));
    const PoseWarp pose_warp{this, &frame};
    std::array<PoseParameters, kRefinedAgain> kept{};
    std::array<S, kRefinedAgain> kept_cost{};
    kept_cost.fill(std::numeric_limits<S>::max());
    iterations = 0;
    for (int k = 0; k < kSweep; ++k) {
      using std::cos;
      using std::sin;
      const S phi = S(2) * kPi<S> * S(k) / S(kSweep);
      Eigen::Matrix<S, 2, 2> q;
      q << cos(phi), -sin(phi), sin(phi), cos(phi);
      const Eigen::Matrix<S, 2, 2> a = current_root * q * desired_inverse_root;
      for (const S tilt_sign : {S(1), S(-1)}) {
        S c = S(0);
        int n = 0;
        const PoseParameters fitted =
            refine<6>(pose_of_affine(a, tilt_sign, frame), c, n, kGlobalIterations, kGlobalDamping, pose_warp, measured);
        iterations += n;
        std::size_t worst = 0;
        for (std::size_t i = 1; i < kept.size(); ++i) worst = kept_cost[i] > kept_cost[worst] ? i : worst;
        if (c < kept_cost[worst]) {
          kept_cost[worst] = c;
          kept[worst] = fitted;
        }
      }
    }
    PoseParameters best{};
    cost = std::numeric_limits<S>::max();
    for (std::size_t i = 0; i < kept.size(); ++i) {
      if (!(kept_cost[i] < std::numeric_limits<S>::max())) continue;
      S c = S(0);
      int n = 0;
      const PoseParameters fitted = refine<6>(kept[i], c, n, kGlobalIterations, kGlobalDamping, pose_warp, measured);
      iterations += n;
      if (c < cost) {
        cost = c;
        best = fitted;
      }
    }
    return best;
  }

  // The pose whose homography's 2 × 2 block is the affine map `a` (in the frames): in the image
  // coordinates that block is λ times the upper 2 × 2 block of cRc*, completed to a rotation with
  // the third components of its first two columns (their sign, the tilt's, is the one thing an
  // affine image cannot tell: both are tried).
  PoseParameters pose_of_affine(const Eigen::Matrix<S, 2, 2>& a, S tilt_sign, const MomentFrame<S>& frame) const {
    using std::sqrt;
    Eigen::Matrix<S, 3, 3> framed = Eigen::Matrix<S, 3, 3>::Identity();
    framed.template topLeftCorner<2, 2>() = a;
    Eigen::Matrix<S, 3, 3> h = frame.inverse_matrix() * framed * desired_frame_.matrix();
    const Eigen::Matrix<S, 2, 2> b = h.template topLeftCorner<2, 2>() / h(2, 2);
    const S frobenius = b.squaredNorm();
    const S det = b.determinant();
    const S discriminant = frobenius * frobenius - S(4) * det * det;
    const S largest = sqrt(S(0.5) * (frobenius + sqrt(discriminant > S(0) ? discriminant : S(0))));
    if (!(largest > S(0))) return {};
    const Eigen::Matrix<S, 2, 2> top = b / largest;  // the upper block of cRc*
    const S z1_squared = S(1) - top.col(0).squaredNorm();
    const S z2_squared = S(1) - top.col(1).squaredNorm();
    const S z1 = tilt_sign * sqrt(z1_squared > S(0) ? z1_squared : S(0));
    S z2 = sqrt(z2_squared > S(0) ? z2_squared : S(0));
    // Orthogonal columns: b1·b2 + z1 z2 = 0 fixes z2's sign (and, away from z1 = 0, its value).
    const S dot = top.col(0).dot(top.col(1));
    if (z1 * z1 > S(1e-6)) {
      z2 = -dot / z1;
    } else if (dot * tilt_sign > S(0)) {
      z2 = -z2;
    }
    h /= h(2, 2);
    h(2, 0) = largest * z1;
    h(2, 1) = largest * z2;
    return pose_of_homography(h);
  }

  // The pose nearest a homography h ∝ R + τ e3ᵀ (image coordinates): its first two columns are
  // λ r1, λ r2, the third λ (r3 + τ); r1, r2 by Gram–Schmidt.
  static PoseParameters pose_of_homography(const Eigen::Matrix<S, 3, 3>& h) {
    const S lambda = S(0.5) * (h.col(0).norm() + h.col(1).norm());
    Eigen::Matrix<S, 3, 3> r;
    r.col(0) = h.col(0).normalized();
    r.col(1) = (h.col(1) - r.col(0).dot(h.col(1)) * r.col(0)).normalized();
    r.col(2) = r.col(0).cross(r.col(1));
    const Eigen::Matrix<S, 3, 1> tau = h.col(2) / lambda - r.col(2);
    const Eigen::Matrix<S, 3, 1> w = theta_u(r);
    return {tau(0), tau(1), tau(2), w(0), w(1), w(2)};
  }

  static Eigen::Matrix<S, 2, 2> second_moments(const MomentSet<S>& m) {
    Eigen::Matrix<S, 2, 2> sigma;
    sigma << m(2, 0), m(1, 1), m(1, 1), m(0, 2);
    return sigma / m(0, 0);
  }
  // The square root of a symmetric positive semi-definite 2 × 2 matrix in closed form:
  // √Σ = (Σ + s I)/t with s = √det Σ, t = √(tr Σ + 2 s) (Cayley–Hamilton; Eigen's eigensolver
  // would take its workspace from the heap). Σ = 0 gives 0.
  static Eigen::Matrix<S, 2, 2> root(const Eigen::Matrix<S, 2, 2>& sigma) {
    using std::sqrt;
    const S det = sigma(0, 0) * sigma(1, 1) - sigma(0, 1) * sigma(1, 0);
    const S s = sqrt(det > S(0) ? det : S(0));
    const S trace = sigma(0, 0) + sigma(1, 1) + S(2) * s;
    if (!(trace > S(0))) return Eigen::Matrix<S, 2, 2>::Zero();
    return (sigma + s * Eigen::Matrix<S, 2, 2>::Identity()) / sqrt(trace);
  }
  // (√Σ)⁻¹, the adjugate of √Σ over its determinant; a singular Σ gives the largest finite values
  // rather than infinities (the caller's sweep then loses that start, not the estimate).
  static Eigen::Matrix<S, 2, 2> inverse_root(const Eigen::Matrix<S, 2, 2>& sigma) {
    const Eigen::Matrix<S, 2, 2> r = root(sigma);
    S det = r(0, 0) * r(1, 1) - r(0, 1) * r(1, 0);
    if (!(det > std::numeric_limits<S>::min())) det = std::numeric_limits<S>::min();
    Eigen::Matrix<S, 2, 2> adjugate;
    adjugate << r(1, 1), -r(0, 1), -r(1, 0), r(0, 0);
    return adjugate / det;
  }

  // The pose turned by π about the plane normal through the desired centroid c* = Z*(xg*, yg*, 1):
  // cMc*' = cMc* · (Rz(π), c* − Rz(π) c*), so R' = R Rz(π) and τ' = τ + R (2 xg*, 2 yg*, 0). Of the
  // two, the one with the smaller rotation angle.
  PoseParameters nearer_of_the_half_turn_twins(const PoseParameters& p) const {
    const Eigen::Matrix<S, 3, 3> r = rotation_of(p);
    Eigen::Matrix<S, 3, 3> half_turn = Eigen::Matrix<S, 3, 3>::Identity();
    half_turn(0, 0) = S(-1);
    half_turn(1, 1) = S(-1);
    const Eigen::Matrix<S, 3, 3> twin_rotation = r * half_turn;
    const Eigen::Matrix<S, 3, 1> w = theta_u(twin_rotation);
    using std::sqrt;
    const S angle = sqrt(p[3] * p[3] + p[4] * p[4] + p[5] * p[5]);
    if (!(w.norm() < angle)) return p;
    const Eigen::Matrix<S, 3, 1> shift = r * Eigen::Matrix<S, 3, 1>(S(2) * centroid_x_, S(2) * centroid_y_, S(0));
    return {p[0] + shift(0), p[1] + shift(1), p[2] + shift(2), w(0), w(1), w(2)};
  }

  bool centro_symmetric_ = false;
  S centroid_x_ = S(0);
  S centroid_y_ = S(0);
  MomentFrame<S> desired_frame_{};
  MomentSet<S> desired_{};
  std::array<S, kWarpedMomentCount> weights_{};
  PoseParameters previous_{};
  bool has_previous_ = false;
  bool ready_ = false;
};

}  // namespace vservo
