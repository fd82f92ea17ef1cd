// ArmKinematics: forward kinematics against closed forms, both Jacobians against central finite
// differences of the forward kinematics.
#include <cmath>
#include <random>

#include <Eigen/SVD>
#include <catch2/catch.hpp>

#include "vservo/common/se3.hpp"
#include "vservo/hal/arm_kinematics.hpp"

using namespace vservo;
using namespace vservo::hal;

namespace {

// Uniform configurations inside the Viper 850's joint limits (a fixed seed: reproducible).
std::vector<Vector6d> random_configurations(int count) {
  const ArmParameters p = viper850_parameters();
  std::mt19937 rng(20261214);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Vector6d> qs;
  for (int k = 0; k < count; ++k) {
    Vector6d q;
    for (int i = 0; i < 6; ++i) q(i) = p.joint_lower(i) + unit(rng) * (p.joint_upper(i) - p.joint_lower(i));
    qs.push_back(q);
  }
  return qs;
}

// Central difference steps: the O(h²) truncation error is h²/6 · |f'''| ≲ 2e-11 (link lengths below
// 1 m, unit angular rates), the rounding error ε|f|/h ≈ 2e-16 · 1 / 1e-5 = 2e-11; measured at most
// 6e-11 over 200 configurations; 1e-9 bounds both and is far below any Jacobian entry that
// matters (a sign or frame error shows as ≥ 1e-2).
constexpr double kStep = 1e-5;
constexpr double kDifferenceTolerance = 1e-9;

}  // namespace

TEST_CASE("forward_kinematics_at_zero_is_the_upright_arm") {
  // At q = 0 every rotation of ViSP's table cancels (θ offsets −π on joints 3 and 6 with α's of
  // ±π/2): the flange frame is parallel to the base, at x = a1 + a2 − a3, z = d1 + d4 + d6.
  const ArmKinematics kinematics(viper850_parameters());
  const Pose<double> m = kinematics.base_M_flange(Vector6d::Zero());
  CHECK((m.linear() - Eigen::Matrix3d::Identity()).norm() < 1e-14);
  CHECK((m.translation() - Eigen::Vector3d(0.075 + 0.365 - 0.090, 0.0, 0.335 + 0.405 + 0.080)).norm() < 1e-15);
}

TEST_CASE("forward_kinematics_matches_visps_closed_form") {
  // vpViper::get_fMe's documented closed form of the translation and of the approach vector (third
  // column), evaluated independently; equal to rounding (1e-14 for terms of order 1).
  const double a1 = 0.075, a2 = 0.365, a3 = 0.090, d1 = 0.335, d4 = 0.405, d6 = 0.080;
  const ArmKinematics kinematics(viper850_parameters());
  for (const Vector6d& q : random_configurations(50)) {
    const double c1 = std::cos(q(0)), s1 = std::sin(q(0)), c2 = std::cos(q(1)), s2 = std::sin(q(1));
    const double c4 = std::cos(q(3)), s4 = std::sin(q(3)), c5 = std::cos(q(4)), s5 = std::sin(q(4));
    const double c23 = std::cos(q(1) + q(2)), s23 = std::sin(q(1) + q(2));
    const double reach = c23 * (c4 * s5 * d6 - a3) + s23 * (c5 * d6 + d4) + a1 + a2 * c2;
    const Eigen::Vector3d t(c1 * reach - s1 * s4 * s5 * d6, s1 * reach + c1 * s4 * s5 * d6,
                            s23 * (a3 - c4 * s5 * d6) + c23 * (c5 * d6 + d4) - a2 * s2 + d1);
    const Eigen::Vector3d z(c1 * (c23 * c4 * s5 + s23 * c5) - s1 * s4 * s5,
                            s1 * (c23 * c4 * s5 + s23 * c5) + c1 * s4 * s5, -s23 * c4 * s5 + c23 * c5);
    const Pose<double> m = kinematics.base_M_flange(q);
    CHECK((m.translation() - t).norm() < 1e-14);
    CHECK((m.linear().col(2) - z).norm() < 1e-14);
  }
}

TEST_CASE("camera_is_the_flange_composed_with_the_hand_eye_transform") {
  const ArmParameters p = viper850_parameters();
  const ArmKinematics kinematics(p);
  for (const Vector6d& q : random_configurations(10)) {
    const Pose<double> expected = kinematics.base_M_flange(q) * p.flange_M_camera;
    CHECK((kinematics.base_M_camera(q).matrix() - expected.matrix()).norm() < 1e-15);
  }
}

TEST_CASE("flange_jacobian_matches_central_differences") {
  // Column i: (ṗ, ω) in the base frame; ω from Ṙ Rᵀ = [ω]×, differenced as θu(R(q+h) R(q−h)ᵀ)/2h.
  const ArmKinematics kinematics(viper850_parameters());
  for (const Vector6d& q : random_configurations(50)) {
    const Matrix6d j = kinematics.flange_jacobian(q);
    for (int i = 0; i < 6; ++i) {
      Vector6d dq = Vector6d::Zero();
      dq(i) = kStep;
      const Pose<double> plus = kinematics.base_M_flange(q + dq);
      const Pose<double> minus = kinematics.base_M_flange(q - dq);
      const Eigen::Vector3d v = (plus.translation() - minus.translation()) / (2 * kStep);
      const Eigen::Vector3d w = theta_u<double>(plus.linear() * minus.linear().transpose()) / (2 * kStep);
      CHECK((j.col(i).head<3>() - v).norm() < kDifferenceTolerance);
      CHECK((j.col(i).tail<3>() - w).norm() < kDifferenceTolerance);
    }
  }
}

TEST_CASE("camera_jacobian_matches_central_differences_of_the_camera_pose") {
  // Column i is the camera twist in the camera frame: v = ᶜR_b ṗ_c and [ω]× = ᶜR_b Ṙ_c, differenced
  // as θu(R(q−h)ᵀ R(q+h))/2h (the body rate; the BCH correction is O(h²)).
  const ArmKinematics kinematics(viper850_parameters());
  for (const Vector6d& q : random_configurations(50)) {
    const Matrix6d j = kinematics.camera_jacobian(q);
    const Pose<double> at = kinematics.base_M_camera(q);
    for (int i = 0; i < 6; ++i) {
      Vector6d dq = Vector6d::Zero();
      dq(i) = kStep;
      const Pose<double> plus = kinematics.base_M_camera(q + dq);
      const Pose<double> minus = kinematics.base_M_camera(q - dq);
      const Eigen::Vector3d v = at.linear().transpose() * (plus.translation() - minus.translation()) / (2 * kStep);
      const Eigen::Vector3d w = theta_u<double>(minus.linear().transpose() * plus.linear()) / (2 * kStep);
      CHECK((j.col(i).head<3>() - v).norm() < kDifferenceTolerance);
      CHECK((j.col(i).tail<3>() - w).norm() < kDifferenceTolerance);
    }
  }
}

TEST_CASE("camera_jacobian_predicts_the_motion_as_a_body_twist") {
  // The convention of se3.hpp and FakeArm: a small joint step δq moves ᵇMc to ᵇMc · exp(J δq) up to
  // O(|δq|²); with |δq| = 1e-6 the mismatch stays below 1e-11 (|J| ≈ 2, second-order terms ≈ 1).
  const ArmKinematics kinematics(viper850_parameters());
  Vector6d dq;
  dq << 0.3, -0.5, 0.2, 0.7, -0.4, 0.6;
  dq *= 1e-6 / dq.norm();
  for (const Vector6d& q : random_configurations(20)) {
    const Pose<double> predicted = kinematics.base_M_camera(q) * twist_exp<double>(kinematics.camera_jacobian(q) * dq);
    CHECK((kinematics.base_M_camera(q + dq).matrix() - predicted.matrix()).norm() < 1e-11);
  }
}

TEST_CASE("wrist_singularity_drops_the_rank_by_one") {
  // q5 = 0 aligns the axes of joints 4 and 6: one singular value vanishes (to rounding), the next
  // stays large. Recorded for the resolver tests that rely on it.
  const ArmParameters p = viper850_parameters();
  const ArmKinematics kinematics(p);
  Vector6d q = p.home;
  q(4) = 0.0;
  const Eigen::JacobiSVD<Matrix6d> svd(kinematics.camera_jacobian(q));
  CHECK(svd.singularValues()(5) < 1e-12);
  CHECK(svd.singularValues()(4) > 0.1);
  const Eigen::JacobiSVD<Matrix6d> home(kinematics.camera_jacobian(p.home));
  CHECK(home.singularValues()(5) > 0.15);  // the ready configuration: 0.19, condition number 9.7
}
