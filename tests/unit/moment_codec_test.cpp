// The moment encoding of MomentSample (docs/protocol.md, "Moment encoding"): the moments survive
// the wire, and the quantisation changes the features, and so the commanded velocity, far less
// than the control law notices — checked at many poses of the paper-like object, dense and points.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "planar_scene.hpp"
#include "vservo/core/pseudo_inverse.hpp"
#include "vservo/core/feature_error.hpp"
#include "vservo/core/feature_interaction.hpp"
#include "vservo/core/invariant_selection.hpp"
#include "vservo/protocol/moment_codec.hpp"
#include "vservo/protocol/sample_assembler.hpp"
#include "vservo/protocol/sample_authentication.hpp"

using namespace vservo;
using namespace vservo::protocol;

namespace {

MomentSet<double> through_the_wire(const MomentSet<double>& m, std::uint8_t counter = 0) {
  const MessageSpec& spec = message(kMomentSample);
  EncodedSample sample = encode_moments(spec, m, counter);
  REQUIRE(sample.status == FrameStatus::ok);
  REQUIRE(sample.frame_count == kMomentFrames);
  SecureChannel channel(AesKey{3, 1, 4});
  authenticate(spec, sample.frames.data(), channel, 0);
  SampleAssembler<double> rx(spec, 1, &channel);
  ReceiveCounters counters;
  SampleEvent event = SampleEvent::pending;
  for (int f = 0; f < sample.frame_count; ++f) event = rx.accept(sample.frames[static_cast<std::size_t>(f)], counters);
  REQUIRE(event == SampleEvent::complete);
  const DecodedMoments<double> decoded = moments_from_signal_values(rx.values());
  REQUIRE(decoded.valid);
  return decoded.moments;
}

Pose<double> random_pose(std::mt19937& rng) {
  std::uniform_real_distribution<double> tilt(-0.5, 0.5);
  std::uniform_real_distribution<double> shift(-0.08, 0.08);
  std::uniform_real_distribution<double> depth(0.35, 0.9);
  return test::camera_pose(depth(rng), Eigen::Vector3d(tilt(rng), tilt(rng), 3.0 * tilt(rng)), shift(rng), shift(rng));
}

}  // namespace

TEST_CASE("raw_moments_from_centred_inverts_centred_moments") {
  const MomentSet<double> m = test::image_polygon_moments(test::camera_pose(0.6, {0.3, -0.2, 0.4}, 0.05, -0.02),
                                                          test::complex_shape());
  const MomentArray<double> mu_all = centred_moments(m.m, kMaxMomentOrder);
  const MomentArray<double> back = raw_moments_from_centred(mu_all, m.m[1] / m.m[0], m.m[2] / m.m[0], kMaxMomentOrder);
  for (int k = 0; k < kMomentCount; ++k) {
    CHECK(back[static_cast<std::size_t>(k)] == Approx(m.m[static_cast<std::size_t>(k)]).epsilon(1e-9).margin(1e-15));
  }
}

TEST_CASE("moment_sample_round_trip_keeps_the_features_far_below_measurement_noise") {
  // Image measurement of the invariants is good to ~1e-3 at best (foundation note: median 1.4e-3
  // against exact moments); xn, yn, an to ~1e-4. The wire must stay two decades below: 1e-5 on
  // every feature (α in rad).
  std::mt19937 rng(11);
  const auto object = test::complex_shape();
  const Pose<double> desired_pose = test::camera_pose(0.5);
  const Plane<double> plane = Plane<double>::fronto_parallel(0.5);
  for (const bool dense : {true, false}) {
    const auto moments_of = dense ? test::image_polygon_moments : test::image_point_moments;
    const MomentSet<double> desired = moments_of(desired_pose, object);
    const FeatureConfig config = select_invariants(desired, plane, 0.5, ObjectSymmetry::non_symmetric).config;
    const ReferenceResult<double> reference = make_feature_reference(desired, 0.5, config);
    REQUIRE(reference.status == FeatureStatus::ok);
    double worst = 0.0;
    for (int trial = 0; trial < 40; ++trial) {
      const MomentSet<double> m = moments_of(random_pose(rng), object);
      const FeatureEvaluation<double> exact = compute_features(m, config, reference.reference);
      const FeatureEvaluation<double> wire = compute_features(through_the_wire(m), config, reference.reference);
      REQUIRE(exact.status == FeatureStatus::ok);
      REQUIRE(wire.status == FeatureStatus::ok);
      const FeatureVector<double> diff = feature_error(wire.s, exact.s, config.alpha);
      worst = std::max(worst, diff.cwiseAbs().maxCoeff());
    }
    INFO((dense ? "dense" : "points") << ": worst feature change " << worst);
    CHECK(worst < 1e-5);
  }
}

TEST_CASE("moment_sample_quantisation_shifts_the_converged_pose_by_far_less_than_the_target") {
  // The servo drives the received features to s*, so a wire error Δs becomes a pose bias of about
  // L*⁺ Δs at convergence. The closed-loop target is 1 mm and 0.1°; the wire must stay
  // ten times below — 100 µm and 0.01° — at every pose of the test set, tilts up to 0.5 rad
  // included (measured: 36 µm and 0.004° worst, from the fifth-order invariant c10; the image
  // measurement of the invariants themselves is some 100 times noisier than the wire).
  std::mt19937 rng(5);
  const auto object = test::complex_shape();
  const Plane<double> plane = Plane<double>::fronto_parallel(0.5);
  for (const bool dense : {true, false}) {
    const auto moments_of = dense ? test::image_polygon_moments : test::image_point_moments;
    const MomentSet<double> desired = moments_of(test::camera_pose(0.5), object);
    const FeatureConfig config = select_invariants(desired, plane, 0.5, ObjectSymmetry::non_symmetric).config;
    const ReferenceResult<double> reference = make_feature_reference(desired, 0.5, config);
    const FeatureSample<double> star = compute_features_and_interaction(desired, plane, config, reference.reference);
    REQUIRE(star.status == FeatureStatus::ok);
    const auto inverse = pseudo_inverse(star.interaction);
    double worst_translation = 0.0;
    double worst_rotation = 0.0;
    for (int trial = 0; trial < 40; ++trial) {
      const MomentSet<double> m = moments_of(random_pose(rng), object);
      const FeatureEvaluation<double> exact = compute_features(m, config, reference.reference);
      const FeatureEvaluation<double> wire = compute_features(through_the_wire(m), config, reference.reference);
      const Twist<double> bias = inverse.matrix * feature_error(wire.s, exact.s, config.alpha);
      worst_translation = std::max(worst_translation, bias.head<3>().norm());
      worst_rotation = std::max(worst_rotation, bias.tail<3>().norm());
    }
    INFO((dense ? "dense" : "points") << ": worst bias " << worst_translation * 1e6 << " um, "
                                      << worst_rotation * 180.0 / M_PI << " deg");
    CHECK(worst_translation < 100e-6);
    CHECK(worst_rotation * 180.0 / M_PI < 0.01);
  }
}

TEST_CASE("moment_encoder_refuses_objects_it_cannot_describe") {
  const MessageSpec& spec = message(kMomentSample);
  MomentSet<double> empty;
  CHECK(encode_moments(spec, empty, 0).status == FrameStatus::out_of_range);
  MomentSet<double> nan = test::image_polygon_moments(test::camera_pose(0.5), test::complex_shape());
  nan.m[20] = std::nan("");
  CHECK(encode_moments(spec, nan, 0).status == FrameStatus::out_of_range);
  // Two tiny blobs far apart: η60 = E[x^6]/E[x^2]^3 grows without bound; refused, not clipped.
  MomentSet<double> spread;
  spread.kind = MomentKind::discrete;
  const std::vector<Eigen::Vector2d> points = {{0, 0}, {0, 0}, {0, 0}, {0, 0}, {0, 0}, {0, 0}, {0, 0}, {0, 0},
                                               {0, 0}, {0, 0}, {0, 0}, {0, 0}, {0, 0}, {0, 0}, {0, 0}, {0.5, 0.01}};
  for (const auto& p : points) {
    for_each_moment(kMaxMomentOrder, [&](int i, int j, int index) {
      spread.m[static_cast<std::size_t>(index)] += std::pow(p.x(), i) * std::pow(p.y(), j);
    });
  }
  CHECK(encode_moments(spec, spread, 0).status == FrameStatus::out_of_range);
}

TEST_CASE("moment_kind_survives_the_wire") {
  const auto object = test::complex_shape();
  const MomentSet<double> points = test::image_point_moments(test::camera_pose(0.5), object);
  CHECK(through_the_wire(points).kind == MomentKind::discrete);
  const MomentSet<double> dense = test::image_polygon_moments(test::camera_pose(0.5), object);
  CHECK(through_the_wire(dense).kind == MomentKind::dense);
}
