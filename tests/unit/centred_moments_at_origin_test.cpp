// centred_moments_at_origin: the three-term centring of a moment array whose centroid is the origin
// in value equals the full binomial expansion (centred_moments) bit for bit in Q15.16, values and
// interaction rows alike, on the wire's normalised moments of dense and point objects; an array
// that is not centred, and floating point, take the expansion itself.
#include <catch2/catch.hpp>

#include <random>

#include "planar_scene.hpp"
#include "vservo/core/centred_moments_at_origin.hpp"
#include "vservo/core/normalised_moment_interaction.hpp"
#include "vservo/fixed/fixed_point.hpp"
#include "vservo/protocol/normalised_moment_codec.hpp"

using namespace vservo;

namespace {

using Q16 = fixed::Fixed<16>;
using JetQ16 = Jet<Q16, 6>;

NormalisedMoments<Q16> from_wire(const MomentSet<double>& m) {
  const protocol::EncodedSample sample = protocol::encode_moments(protocol::message(protocol::kMomentSample), m, 0);
  REQUIRE(sample.status == protocol::FrameStatus::ok);
  std::array<protocol::Payload, protocol::kMaxFramesPerMessage> payloads{};
  for (std::uint8_t k = 0; k < sample.frame_count; ++k) payloads[k] = sample.frames[k].data;
  NormalisedMoments<Q16> n;
  REQUIRE(protocol::normalised_moments_from_frames(protocol::message(protocol::kMomentSample), payloads.data(), n));
  return n;
}

void check_bitwise_equal(const MomentArray<JetQ16>& a, const MomentArray<JetQ16>& b) {
  for (std::size_t k = 0; k < a.size(); ++k) {
    INFO("moment " << k);
    CHECK(a[k].a == b[k].a);
    for (int j = 0; j < 6; ++j) CHECK(a[k].v(j) == b[k].v(j));
  }
}

std::vector<MomentSet<double>> objects_in_view() {
  std::mt19937 rng(5);
  const auto points = test::random_points(rng, 30, 0.1);
  std::vector<MomentSet<double>> out;
  for (const auto& cMo : {test::camera_pose(0.5), test::camera_pose(0.6, Eigen::Vector3d(0.3, -0.2, 0.7), 0.05, -0.03),
                          test::camera_pose(0.56, {0.12, -0.1, 0.35}, 0.03, -0.02)}) {
    out.push_back(test::image_polygon_moments(cMo, test::complex_shape()));
    out.push_back(test::image_polygon_moments(cMo, test::rectangle(0.08, 0.04)));
    out.push_back(test::image_point_moments(cMo, points));
  }
  return out;
}

}  // namespace

TEST_CASE("centring_at_the_origin_equals_the_binomial_expansion_bit_for_bit_in_fixed_point", "[fixed]") {
  const Plane<Q16> plane = Plane<Q16>::fronto_parallel(Q16(0.5));
  for (const MomentSet<double>& m : objects_in_view()) {
    fixed::clear_saturation();
    const MomentArray<JetQ16> jets = normalised_moment_jets(from_wire(m), plane);
    REQUIRE(jets[moment_index(1, 0)].a == Q16(0));
    REQUIRE(jets[moment_index(0, 1)].a == Q16(0));
    check_bitwise_equal(centred_moments_at_origin(jets, kMaxInteractionOrder),
                        centred_moments(jets, kMaxInteractionOrder));
    CHECK(fixed::saturation_count() == 0);
  }
}

TEST_CASE("centring_off_the_origin_takes_the_binomial_expansion", "[fixed]") {
  const Plane<Q16> plane = Plane<Q16>::fronto_parallel(Q16(0.5));
  MomentArray<JetQ16> jets = normalised_moment_jets(from_wire(objects_in_view()[1]), plane);
  jets[moment_index(1, 0)].a = Q16(0.01);
  check_bitwise_equal(centred_moments_at_origin(jets, kMaxInteractionOrder), centred_moments(jets, kMaxInteractionOrder));
  const MomentSet<double> raw = objects_in_view()[1];
  const MomentArray<double> in_double = centred_moments_at_origin(raw.m, kMaxInteractionOrder);
  const MomentArray<double> expanded = centred_moments(raw.m, kMaxInteractionOrder);
  for (std::size_t k = 0; k < in_double.size(); ++k) CHECK(in_double[k] == expanded[k]);
}
