// The object's motion in the world: still before its start, a conveyor's constant velocity in the
// base frame (the displacement is v·(t − t0) exactly, the orientation unchanged), and a hand's
// smooth motion that starts at rest (zero displacement and velocity at t0, by finite differences)
// and stays within its amplitudes.
#include <catch2/catch.hpp>

#include "vservo/sil/object_motion.hpp"

using namespace vservo;

namespace {

Pose<double> some_object_pose() {
  Pose<double> p = Pose<double>::Identity();
  p.translation() << 0.6, -0.1, 0.2;
  p.linear() = rotation_exp<double>(Eigen::Vector3d(0.3, -0.2, 1.0));
  return p;
}

double angle_between(const Pose<double>& a, const Pose<double>& b) {
  return theta_u(Eigen::Matrix3d(a.linear().transpose() * b.linear())).norm();
}

}  // namespace

TEST_CASE("a_still_object_stays_where_it_is") {
  const sil::ObjectMotion still(sil::ObjectMotionSpec{}, 0.0);
  const Pose<double> p = some_object_pose();
  CHECK((still.base_M_object(p, 12.5).matrix() - p.matrix()).norm() == 0.0);
}

TEST_CASE("a_conveyor_moves_the_object_at_its_velocity_from_its_start") {
  sil::ObjectMotionSpec spec;
  spec.kind = sil::MotionKind::conveyor;
  spec.velocity << 0.05, -0.02, 0.0;
  const sil::ObjectMotion conveyor(spec, 1.0);
  const Pose<double> p = some_object_pose();
  CHECK((conveyor.base_M_object(p, 0.5).matrix() - p.matrix()).norm() == 0.0);  // before its start
  const Pose<double> later = conveyor.base_M_object(p, 3.0);
  CHECK((later.translation() - p.translation() - 2.0 * spec.velocity).norm() < 1e-15);
  CHECK(angle_between(later, p) < 1e-15);
}

TEST_CASE("a_hand_motion_starts_at_rest_and_stays_within_its_amplitudes") {
  sil::ObjectMotionSpec spec;
  spec.kind = sil::MotionKind::hand;
  spec.translation_amplitude << 0.04, 0.03, 0.02;
  spec.rotation_amplitude_deg << 10.0, 5.0, 15.0;
  spec.period_s = 4.0;
  const double start = 2.0;
  const sil::ObjectMotion hand(spec, start);
  const Pose<double> p = some_object_pose();
  // At rest at its start: the displacement after h grows as h³ (ramp h² × sine h), so its finite
  // difference velocity is O(h²).
  const double h = 1e-3;
  const Pose<double> just_after = hand.base_M_object(p, start + h);
  CHECK((just_after.translation() - p.translation()).norm() / h < 1e-4);
  CHECK(angle_between(just_after, p) / h < 1e-4);
  double largest_offset = 0.0;
  double largest_angle = 0.0;
  for (double t = start; t < start + 3.0 * spec.period_s; t += 0.01) {
    const Pose<double> q = hand.base_M_object(p, t);
    largest_offset = std::max(largest_offset, (q.translation() - p.translation()).cwiseAbs().maxCoeff());
    largest_angle = std::max(largest_angle, angle_between(q, p));
  }
  CHECK(largest_offset <= 0.04 + 1e-12);
  CHECK(largest_offset > 0.035);  // it does move by about its amplitude
  // The rotation vector's components are each within their amplitude: its norm within theirs.
  CHECK(largest_angle <= Eigen::Vector3d(10.0, 5.0, 15.0).norm() * M_PI / 180.0 + 1e-12);
  CHECK(largest_angle > 10.0 * M_PI / 180.0);
}
