// Identities of the rigid-motion helpers: exp∘log = id on SO(3), small-angle branches continuous,
// twist_exp composes like a flow, and its derivative at 0 is the twist.
#include <catch2/catch.hpp>

#include <random>

#include "vservo/common/se3.hpp"

using namespace vservo;

TEST_CASE("theta_u_inverts_rotation_exp_from_zero_to_pi", "[se3]") {
  std::mt19937 rng(53);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (double angle : {0.0, 1e-9, 1e-5, 1e-3, 0.1, 1.0, 2.5, 3.0, 3.11, 3.14, M_PI - 1e-7}) {
    for (int trial = 0; trial < 5; ++trial) {
      const Eigen::Vector3d axis = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
      const Eigen::Vector3d tu = angle * axis;
      const Eigen::Matrix3d r = rotation_exp(tu);
      INFO("angle " << angle);
      CHECK((r * r.transpose() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-14);
      CHECK((r - Eigen::AngleAxisd(angle, axis).toRotationMatrix()).cwiseAbs().maxCoeff() < 1e-14);
      CHECK((theta_u(r) - tu).norm() < 1e-9);
    }
  }
}

TEST_CASE("twist_exp_is_a_one_parameter_group", "[se3]") {
  Twist<double> xi;
  xi << 0.3, -0.1, 0.2, 0.4, 0.7, -0.5;
  const Pose<double> once = twist_exp(Twist<double>(2.0 * xi));
  const Pose<double> twice = twist_exp(xi) * twist_exp(xi);
  CHECK((once.matrix() - twice.matrix()).cwiseAbs().maxCoeff() < 1e-14);
  CHECK((twist_exp(Twist<double>(Twist<double>::Zero())).matrix() - Eigen::Matrix4d::Identity()).isZero(0.0));
  // d/dt exp(t ξ) at 0: linear velocity v and angular velocity [ω]×.
  const double h = 1e-6;
  const Pose<double> step = twist_exp(Twist<double>(h * xi));
  CHECK(((step.translation() / h) - xi.head<3>()).norm() < 1e-6);
  CHECK((((step.linear() - Eigen::Matrix3d::Identity()) / h) - skew(Eigen::Vector3d(xi.tail<3>()))).cwiseAbs().maxCoeff() < 1e-6);
}
