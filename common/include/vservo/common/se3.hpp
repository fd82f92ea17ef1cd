// Rigid motions: the exponential map of a camera twist and the θu parametrisation of rotations,
// with explicit small-angle branches. Conventions of the visual-servoing literature (Chaumette &
// Hutchinson 2006): a twist is (v, ω), the camera's linear and angular velocity in its own frame;
// a pose aMb maps coordinates in frame b to frame a; a camera moving with twist ξ for time dt goes
// from wMc to wMc · exp(ξ dt).
#pragma once

#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace vservo {

template <typename S>
using Twist = Eigen::Matrix<S, 6, 1>;
template <typename S>
using Pose = Eigen::Transform<S, 3, Eigen::Isometry>;

template <typename S>
Eigen::Matrix<S, 3, 3> skew(const Eigen::Matrix<S, 3, 1>& w) {
  Eigen::Matrix<S, 3, 3> m;
  m << S(0), -w.z(), w.y(), w.z(), S(0), -w.x(), -w.y(), w.x(), S(0);
  return m;
}

// Rodrigues: R = I + sinθ/θ [θu]× + (1 − cosθ)/θ² [θu]×², with Taylor terms below θ² < ε.
template <typename S>
Eigen::Matrix<S, 3, 3> rotation_exp(const Eigen::Matrix<S, 3, 1>& theta_u) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const S theta2 = theta_u.squaredNorm();
  const Eigen::Matrix<S, 3, 3> k = skew(theta_u);
  S sinc{};  // sinθ/θ
  S cosc{};  // (1 − cosθ)/θ²
  if (theta2 < Eigen::NumTraits<S>::epsilon()) {
    sinc = S(1) - theta2 / S(6);
    cosc = S(0.5) - theta2 / S(24);
  } else {
    const S theta = sqrt(theta2);
    sinc = sin(theta) / theta;
    cosc = (S(1) - cos(theta)) / theta2;
  }
  return Eigen::Matrix<S, 3, 3>::Identity() + sinc * k + cosc * k * k;
}

// θu of a rotation matrix (log map of SO(3)), θ in [0, π]. Below π/2 the axis comes from the
// antisymmetric part (R − Rᵀ)/2 = sinθ [u]×; above it, where sinθ loses precision, from the
// symmetric part (R + Rᵀ)/2 = cosθ I + (1 − cosθ) uuᵀ, its sign from the antisymmetric part.
template <typename S>
Eigen::Matrix<S, 3, 1> theta_u(const Eigen::Matrix<S, 3, 3>& r) {
  using std::atan2;
  using std::sqrt;
  const Eigen::Matrix<S, 3, 1> w(r(2, 1) - r(1, 2), r(0, 2) - r(2, 0), r(1, 0) - r(0, 1));  // 2 sinθ u
  const S sin2 = w.norm();
  const S cos2 = r.trace() - S(1);  // 2 cosθ
  const S theta = atan2(sin2, cos2);
  if (theta < S(1e-3)) {
    return (S(0.5) + theta * theta / S(12)) * w;  // θ / (2 sin θ) ≈ 1/2 + θ²/12
  }
  if (cos2 > S(0)) return (theta / sin2) * w;
  const S cos_theta = cos2 / S(2);
  const Eigen::Matrix<S, 3, 3> uut =
      (S(0.5) * (r + r.transpose()) - cos_theta * Eigen::Matrix<S, 3, 3>::Identity()) / (S(1) - cos_theta);
  int k = 0;
  uut.diagonal().maxCoeff(&k);
  Eigen::Matrix<S, 3, 1> u = uut.col(k) / sqrt(uut(k, k));
  if (u.dot(w) < S(0)) u = -u;
  return theta * u;
}

// exp of a twist ξ = (v, ω): R = exp([ω]×), t = V v with V = I + (1 − cosθ)/θ² [ω]× + (θ − sinθ)/θ³ [ω]×².
template <typename S>
Pose<S> twist_exp(const Twist<S>& xi) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const Eigen::Matrix<S, 3, 1> v = xi.template head<3>();
  const Eigen::Matrix<S, 3, 1> w = xi.template tail<3>();
  const S theta2 = w.squaredNorm();
  const Eigen::Matrix<S, 3, 3> k = skew(w);
  S a;  // (1 − cosθ)/θ²
  S b;  // (θ − sinθ)/θ³
  if (theta2 < Eigen::NumTraits<S>::epsilon()) {
    a = S(0.5) - theta2 / S(24);
    b = S(1) / S(6) - theta2 / S(120);
  } else {
    const S theta = sqrt(theta2);
    a = (S(1) - cos(theta)) / theta2;
    b = (theta - sin(theta)) / (theta2 * theta);
  }
  Pose<S> m = Pose<S>::Identity();
  m.linear() = rotation_exp(w);
  m.translation() = (Eigen::Matrix<S, 3, 3>::Identity() + a * k + b * k * k) * v;
  return m;
}

}  // namespace vservo
