// The fixed-point moment servo's step (fixed_step_bench.cpp's Q11.20 run, the controller's scalar;
// Q15.16 with VSERVO_PROFILE_FRACTION_BITS=16) repeated on one sample,
// for a per-function instruction profile (profile_functions.py): the sample is encoded once, then
// decoded and stepped VSERVO_PROFILE_STEPS times. An image with 0 steps is the baseline the
// profiler subtracts (set-up, encoding, start and exit), so the difference is the steps' alone.
// With VSERVO_PROFILE_CLOSED_LOOP the camera moves by each step's velocity, as in the bench, from
// its start: the law's SVD then rotates as it does in a servo (on one repeated sample its warm
// start leaves nothing to rotate). The scene's moments and encoding are then in the difference
// too, outside MomentServo::step, whose inclusive count is the step's.
#include <catch2/catch.hpp>

#include "planar_scene.hpp"
#include "vservo/core/moment_servo.hpp"
#include "vservo/fixed/fixed_point.hpp"
#include "vservo/protocol/normalised_moment_codec.hpp"

#ifndef VSERVO_PROFILE_FRACTION_BITS
#define VSERVO_PROFILE_FRACTION_BITS 20
#endif
#ifndef VSERVO_PROFILE_STEPS
#define VSERVO_PROFILE_STEPS 20
#endif

using namespace vservo;

namespace {

using Scalar = fixed::Fixed<VSERVO_PROFILE_FRACTION_BITS>;

std::array<protocol::Payload, protocol::kMaxFramesPerMessage> frames_of(const MomentSet<double>& m) {
  const protocol::EncodedSample sample = protocol::encode_moments(protocol::message(protocol::kMomentSample), m, 0);
  std::array<protocol::Payload, protocol::kMaxFramesPerMessage> payloads{};
  for (std::uint8_t k = 0; k < sample.frame_count; ++k) payloads[k] = sample.frames[k].data;
  return payloads;
}

InteractionModel profiled_model() {
#ifdef VSERVO_PROFILE_DESIRED
  return InteractionModel::desired;
#else
  return InteractionModel::current;
#endif
}

}  // namespace

TEST_CASE("fixed_moment_servo_step_profile") {
  const auto shape = test::complex_shape();
  const auto spec = protocol::message(protocol::kMomentSample);
  MomentServoSettings settings;
  settings.automatic_invariants = false;
  settings.first = Invariant::c6;
  settings.second = Invariant::c7;
  settings.model = profiled_model();
  NormalisedMoments<Scalar> moments;
  const auto desired = frames_of(test::image_polygon_moments(test::camera_pose(0.5), shape));
  REQUIRE(protocol::normalised_moments_from_frames(spec, desired.data(), moments));
  MomentServo<Scalar> servo;
  REQUIRE(servo.set_desired(moments, Scalar(0.5), settings) == FeatureStatus::ok);
  ControlLawConfig<Scalar> law;
  law.gain = {Scalar(1.0), Scalar(1.0), Scalar(0)};
  const Pose<double> start = test::camera_pose(0.56, {0.12, -0.1, 0.35}, 0.03, -0.02);
#ifdef VSERVO_PROFILE_CLOSED_LOOP
  Pose<double> cMo = start;
#else
  const auto frames = frames_of(test::image_polygon_moments(start, shape));
#endif
  int ok = 0;
  for (int k = 0; k < VSERVO_PROFILE_STEPS; ++k) {
#ifdef VSERVO_PROFILE_CLOSED_LOOP
    const auto frames = frames_of(test::image_polygon_moments(cMo, shape));
#endif
    fixed::clear_saturation();
    const bool decoded = protocol::normalised_moments_from_frames(spec, frames.data(), moments);
    const MomentServoStep<Scalar> step = servo.step(moments, law);
    ok += decoded && step.ok() ? 1 : 0;
#ifdef VSERVO_PROFILE_CLOSED_LOOP
    Twist<double> v;
    for (int j = 0; j < 6; ++j) v(j) = static_cast<double>(step.command.velocity(j));
    cMo = test::move_camera(cMo, v * 0.02);
#endif
  }
  CHECK(ok == VSERVO_PROFILE_STEPS);
}
