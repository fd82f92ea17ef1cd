// The 2½D visual servo of paper §3 (Malis, Chaumette, Boudet, IEEE T-RA 15(2), 1999) on the pose cMo
// the model-based tracker measures. Features of the object origin P (the tracked reference point)
// and of the rotation between the current and the desired camera frames:
//
//   s = (x, y, log(Z/Z*), θu),  x = X/Z, y = Y/Z with (X, Y, Z) = cto,   θu = θu(c*Rc),  c*Rc = c*Ro · cRoᵀ
//   s* = (x*, y*, 0, 0)
//
//   L = | −1/Z   0    x/Z    xy     −(1+x²)   y  |
//       |  0   −1/Z   y/Z   1+y²    −xy      −x  |
//       |  0     0   −1/Z    −y      x        0  |
//       |  0     0    0         L_ω              |
//
//   L_ω = I + (θ/2)[u]× + (1 − sinc θ / sinc²(θ/2)) [u]×²  (θu taken from c*Rc: the camera's own
//   rotation ω right-multiplies c*Rc, so L_ω is the inverse right Jacobian of SO(3)).
//
// L is block upper-triangular and invertible for Z > 0 and θ < 2π: translations and rotations are
// decoupled, and the image point follows a straight line. The control law is the shared one
// (control_law.hpp): v = −λ L⁺ (s − s*) with saturation.
#pragma once

#include <cmath>

#include <Eigen/Core>

#include "vservo/common/se3.hpp"
#include "vservo/core/control_law.hpp"
#include "vservo/core/feature_set.hpp"

namespace vservo {

template <typename S>
using Vector3 = Eigen::Matrix<S, 3, 1>;

template <typename S>
struct PoseFeatures {
  bool valid = false;  // false: object behind the camera, non-finite or |θ| > π input
  FeatureVector<S> error = FeatureVector<S>::Zero();
  InteractionMatrix<S> interaction = InteractionMatrix<S>::Zero();
};

template <typename S>
bool pose_is_valid(const Vector3<S>& translation, const Vector3<S>& theta_u) {
  return translation.allFinite() && theta_u.allFinite() && translation.z() > S(0) &&
         theta_u.norm() <= kPi<S> * S(1.0001);
}

// L_ω of θu(c*Rc) (header comment); the θ → 0 limit of the last coefficient is 0 (it is θ²/12).
template <typename S>
Eigen::Matrix<S, 3, 3> theta_u_interaction(const Vector3<S>& theta_u) {
  using std::sin;
  const S theta = theta_u.norm();
  Eigen::Matrix<S, 3, 3> l = Eigen::Matrix<S, 3, 3>::Identity() + S(0.5) * skew(theta_u);
  if (theta > S(1e-4)) {
    const Eigen::Matrix<S, 3, 3> u = skew<S>(theta_u / theta);
    const S sinc = sin(theta) / theta;
    const S half = sin(theta / S(2)) / (theta / S(2));
    l += (S(1) - sinc / (half * half)) * u * u;
  } else {
    l += (S(1) / S(12)) * skew(theta_u) * skew(theta_u);  // series: (1 − sinc/sinc²(θ/2)) ≈ θ²/12
  }
  return l;
}

// Features, error and L from the measured cMo and the desired c*Mo (each as translation and θu).
template <typename S>
PoseFeatures<S> pose_features(const Vector3<S>& translation, const Vector3<S>& theta_u,
                              const Vector3<S>& desired_translation, const Vector3<S>& desired_theta_u) {
  using std::log;
  PoseFeatures<S> out;
  if (!pose_is_valid(translation, theta_u) || !pose_is_valid(desired_translation, desired_theta_u)) return out;
  const S z = translation.z();
  const S x = translation.x() / z;
  const S y = translation.y() / z;
  const S z_star = desired_translation.z();
  const Eigen::Matrix<S, 3, 3> desired_to_current =
      rotation_exp(desired_theta_u) * rotation_exp(theta_u).transpose();  // c*Rc
  const Vector3<S> rotation_error = vservo::theta_u(desired_to_current);

  out.error << x - desired_translation.x() / z_star, y - desired_translation.y() / z_star, log(z / z_star),
      rotation_error;
  InteractionMatrix<S>& l = out.interaction;
  l.setZero();
  l.row(0) << -S(1) / z, S(0), x / z, x * y, -(S(1) + x * x), y;
  l.row(1) << S(0), -S(1) / z, y / z, S(1) + y * y, -x * y, -x;
  l.row(2) << S(0), S(0), -S(1) / z, -y, x, S(0);
  l.template block<3, 3>(3, 3) = theta_u_interaction(rotation_error);
  out.valid = out.error.allFinite() && l.allFinite();
  return out;
}

}  // namespace vservo
