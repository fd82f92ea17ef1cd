#include "vservo/tracker/cylinder_limbs.hpp"

#include <cmath>

#include <Eigen/Geometry>
#include <Eigen/LU>

namespace vservo::tracker {

CylinderLimb cylinder_limb(const Eigen::Vector3d& axis_first_c, const Eigen::Vector3d& axis_second_c, double radius,
                           int side) {
  CylinderLimb limb;
  const Eigen::Vector3d& a = axis_first_c;
  const Eigen::Vector3d axis = axis_second_c - axis_first_c;
  const double length = axis.norm();
  if (length < 1e-12) return limb;
  const Eigen::Vector3d u = axis / length;
  const Eigen::Vector3d w = a.dot(u) * u - a;
  const double d = w.norm();
  if (d <= radius * (1.0 + 1e-9)) return limb;  // the centre is inside (or on) the cylinder
  const Eigen::Vector3d w_hat = w / d;
  const double c = radius / d;
  const double s = (side == 0 ? 1.0 : -1.0) * std::sqrt(1.0 - c * c);
  const Eigen::Vector3d n = c * w_hat + s * u.cross(w_hat);
  limb.first_c = a + radius * n;
  limb.second_c = axis_second_c + radius * n;
  const double k = std::hypot(n.x(), n.y());
  if (k < 1e-12) return limb;
  // ṅ = M⁻¹ B (v, ω): rows of M are the constraints' gradients, B their right-hand sides.
  Eigen::Matrix3d m;
  m.row(0) = u.transpose();
  m.row(1) = a.transpose();
  m.row(2) = n.transpose();
  Eigen::Matrix<double, 3, 6> b = Eigen::Matrix<double, 3, 6>::Zero();
  b.block<1, 3>(0, 3) = u.cross(n).transpose();
  b.block<1, 3>(1, 0) = n.transpose();
  b.block<1, 3>(1, 3) = a.cross(n).transpose();
  const Eigen::FullPivLU<Eigen::Matrix3d> lu(m);
  if (!lu.isInvertible()) return limb;
  const Eigen::Matrix<double, 3, 6> n_dot = lu.solve(b);
  limb.line.theta = std::atan2(n.y(), n.x());
  limb.line.rho = -n.z() / k;
  const double k2 = k * k;
  limb.line.theta_row = (n.x() * n_dot.row(1) - n.y() * n_dot.row(0)) / k2;
  limb.line.rho_row = -n_dot.row(2) / k + n.z() * (n.x() * n_dot.row(0) + n.y() * n_dot.row(1)) / (k2 * k);
  limb.line.valid = true;
  return limb;
}

}  // namespace vservo::tracker
