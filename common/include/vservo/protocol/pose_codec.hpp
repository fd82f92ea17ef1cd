// ObjectPose and DesiredPose ⇄ a pose sample: cMo as translation (m) and θu (rad), with the
// tracker's quality figures. Resolution 0.95 µm and 0.48 µrad: far below any tracker's noise.
#pragma once

#include <cmath>
#include <cstdint>

#include <Eigen/Core>

#include "vservo/protocol/message_catalogue.hpp"
#include "vservo/protocol/message_frames.hpp"

namespace vservo::protocol {

template <typename S>
struct PoseSample {
  Eigen::Matrix<S, 3, 1> translation = Eigen::Matrix<S, 3, 1>::Zero();  // of cMo, metres
  Eigen::Matrix<S, 3, 1> theta_u = Eigen::Matrix<S, 3, 1>::Zero();      // of cMo, radians, |θ| <= π
  S inlier_ratio = S(1);
  S residual_px = S(0);
  S sites = S(0);
};

template <typename S>
SignalValues<S> pose_signal_values(const PoseSample<S>& pose) {
  SignalValues<S> v{};
  for (int k = 0; k < 3; ++k) {
    v[static_cast<std::size_t>(kPoseTx + k)] = pose.translation(k);
    v[static_cast<std::size_t>(kPoseTux + k)] = pose.theta_u(k);
  }
  v[kPoseInlierRatio] = pose.inlier_ratio;
  v[kPoseResidual] = pose.residual_px;
  v[kPoseSites] = pose.sites;
  return v;
}

template <typename S>
PoseSample<S> pose_from_signal_values(const SignalValues<S>& v) {
  PoseSample<S> pose;
  for (int k = 0; k < 3; ++k) {
    pose.translation(k) = v[static_cast<std::size_t>(kPoseTx + k)];
    pose.theta_u(k) = v[static_cast<std::size_t>(kPoseTux + k)];
  }
  pose.inlier_ratio = v[kPoseInlierRatio];
  pose.residual_px = v[kPoseResidual];
  pose.sites = v[kPoseSites];
  return pose;
}

template <typename S>
EncodedSample encode_pose(const MessageSpec& message, const PoseSample<S>& pose, std::uint8_t counter) {
  return encode_sample(message, pose_signal_values(pose), counter);
}

}  // namespace vservo::protocol
