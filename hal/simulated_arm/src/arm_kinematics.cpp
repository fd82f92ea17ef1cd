#include "vservo/hal/arm_kinematics.hpp"

#include <cmath>

namespace vservo::hal {

Pose<double> dh_transform(const DhJoint& joint, double q) {
  const double theta = q + joint.theta_offset;
  const double ct = std::cos(theta);
  const double st = std::sin(theta);
  const double ca = std::cos(joint.alpha);
  const double sa = std::sin(joint.alpha);
  Pose<double> m = Pose<double>::Identity();
  // Rz(θ) Tz(d) Tx(a) Rx(α), multiplied out.
  m.linear() << ct, -st * ca, st * sa, st, ct * ca, -ct * sa, 0.0, sa, ca;
  m.translation() << joint.a * ct, joint.a * st, joint.d;
  return m;
}

ArmKinematics::ArmKinematics(const ArmParameters& parameters)
    : joints_(parameters.joints), flange_M_camera_(parameters.flange_M_camera) {}

std::array<Pose<double>, 7> ArmKinematics::joint_frames(const Vector6d& q) const {
  std::array<Pose<double>, 7> frames;
  frames[0] = Pose<double>::Identity();
  for (int i = 0; i < 6; ++i) {
    const auto k = static_cast<std::size_t>(i);
    frames[k + 1] = frames[k] * dh_transform(joints_[k], q(i));
  }
  return frames;
}

Pose<double> ArmKinematics::base_M_flange(const Vector6d& q) const { return joint_frames(q)[6]; }

Pose<double> ArmKinematics::base_M_camera(const Vector6d& q) const { return base_M_flange(q) * flange_M_camera_; }

Matrix6d ArmKinematics::flange_jacobian(const Vector6d& q) const {
  const std::array<Pose<double>, 7> frames = joint_frames(q);
  const Eigen::Vector3d p_flange = frames[6].translation();
  Matrix6d jacobian;
  for (int i = 0; i < 6; ++i) {
    const Pose<double>& previous = frames[static_cast<std::size_t>(i)];
    const Eigen::Vector3d z = previous.linear().col(2);
    jacobian.col(i) << z.cross(p_flange - previous.translation()), z;
  }
  return jacobian;
}

Matrix6d ArmKinematics::camera_jacobian(const Vector6d& q) const {
  const Pose<double> flange = base_M_flange(q);
  const Pose<double> camera = flange * flange_M_camera_;
  const Matrix6d jf = flange_jacobian(q);
  // The camera origin moves with ṗ_c = ṗ_f + ω × r, r = p_c − p_f; both then in the camera frame.
  const Eigen::Vector3d r = camera.translation() - flange.translation();
  const Eigen::Matrix3d camera_R_base = camera.linear().transpose();
  Matrix6d jacobian;
  jacobian.topRows<3>() = camera_R_base * (jf.topRows<3>() - skew(r) * jf.bottomRows<3>());
  jacobian.bottomRows<3>() = camera_R_base * jf.bottomRows<3>();
  return jacobian;
}

}  // namespace vservo::hal
