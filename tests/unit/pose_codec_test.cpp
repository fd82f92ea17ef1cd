// ObjectPose through the wire: the quantisation (0.95 µm, 0.48 µrad) moves the pose the 2½D servo
// converges to by far less than the closed-loop target (1 mm, 0.1°): below 2 µm and 1e-4° at any
// pose within the tracker's working volume.
#include <catch2/catch.hpp>

#include <random>

#include "vservo/common/se3.hpp"
#include "vservo/protocol/pose_codec.hpp"
#include "vservo/protocol/sample_assembler.hpp"
#include "vservo/protocol/sample_authentication.hpp"

using namespace vservo;
using namespace vservo::protocol;

TEST_CASE("pose_sample_round_trip_is_far_below_the_servo_target") {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> t(-0.5, 0.5);
  std::uniform_real_distribution<double> z(0.2, 2.0);
  std::uniform_real_distribution<double> r(-1.8, 1.8);
  double worst_translation = 0.0;
  double worst_rotation = 0.0;
  for (int trial = 0; trial < 200; ++trial) {
    PoseSample<double> pose;
    pose.translation = Eigen::Vector3d(t(rng), t(rng), z(rng));
    pose.theta_u = Eigen::Vector3d(r(rng), r(rng), r(rng));
    if (pose.theta_u.norm() > 3.1) continue;
    pose.inlier_ratio = 0.8;
    EncodedSample sample = encode_pose(message(kObjectPose), pose, static_cast<std::uint8_t>(trial % 16));
    REQUIRE(sample.status == FrameStatus::ok);
    SecureChannel channel(AesKey{3, 1, 4});
  authenticate(message(kObjectPose), sample.frames.data(), channel, 0);
  SampleAssembler<double> rx(message(kObjectPose), 1, &channel);
    ReceiveCounters counters;
    SampleEvent event = SampleEvent::pending;
    for (int f = 0; f < sample.frame_count; ++f) event = rx.accept(sample.frames[static_cast<std::size_t>(f)], counters);
    REQUIRE(event == SampleEvent::complete);
    const PoseSample<double> back = pose_from_signal_values(rx.values());
    worst_translation = std::max(worst_translation, (back.translation - pose.translation).norm());
    const Eigen::Matrix3d delta = rotation_exp(back.theta_u) * rotation_exp(pose.theta_u).transpose();
    worst_rotation = std::max(worst_rotation, theta_u(delta).norm());
    CHECK(back.inlier_ratio == Approx(0.8).margin(1e-4));
  }
  CHECK(worst_translation < 2e-6);
  CHECK(worst_rotation * 180.0 / M_PI < 1e-4);
}
