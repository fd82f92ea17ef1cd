// centred_moments_at_origin: the three-term centring of a moment array whose centroid is the origin
// in value, on the wire's normalised moments of dense and point objects in Q15.16: its values are
// the full binomial expansion's (centred_moments) bit for bit, each row entry is the three terms'
// exact sum rounded once, within 1½ ulp of the expansion's, which rounds two of its products; an
// array that is not centred, and floating point, take the expansion itself.
#include <catch2/catch.hpp>

#include <cstdint>
#include <cstdlib>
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

// dm_ij + i m_(i−1,j) d(−x̄) + j m_(i,j−1) d(−ȳ) rounded once (to nearest, ties away from zero), in
// 128-bit integers, from the moments' values and rows (m00 = 1: d(−x̄) = −dm10).
__extension__ using Int128 = __int128;

Q16 rounded_three_term_sum(const MomentArray<JetQ16>& m, int i, int j, int k) {
  const Int128 one = Int128{1} << 16;
  const auto raw = [&](int p, int q) { return Int128{m[static_cast<std::size_t>(moment_index(p, q))].a.raw()}; };
  Int128 exact = Int128{m[static_cast<std::size_t>(moment_index(i, j))].v(k).raw()} * one;
  if (i > 0) exact += i * raw(i - 1, j) * -Int128{m[moment_index(1, 0)].v(k).raw()};
  if (j > 0) exact += j * raw(i, j - 1) * -Int128{m[moment_index(0, 1)].v(k).raw()};
  const Int128 magnitude = exact < 0 ? -exact : exact;
  Int128 quotient = magnitude / one;
  if (2 * (magnitude % one) >= one) ++quotient;
  return Q16::from_raw(static_cast<std::int64_t>(exact < 0 ? -quotient : quotient));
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

TEST_CASE("centring_at_the_origin_keeps_the_expansions_values_and_rounds_each_row_entry_once", "[fixed]") {
  const Plane<Q16> plane = Plane<Q16>::fronto_parallel(Q16(0.5));
  int entries_off_the_expansion = 0;
  for (const MomentSet<double>& m : objects_in_view()) {
    fixed::clear_saturation();
    const MomentArray<JetQ16> jets = normalised_moment_jets(from_wire(m), plane);
    REQUIRE(jets[moment_index(1, 0)].a == Q16(0));
    REQUIRE(jets[moment_index(0, 1)].a == Q16(0));
    REQUIRE(jets[0].a == Q16(1));
    const MomentArray<JetQ16> centred = centred_moments_at_origin(jets, kMaxInteractionOrder);
    const MomentArray<JetQ16> expanded = centred_moments(jets, kMaxInteractionOrder);
    for_each_moment(kMaxInteractionOrder, [&](int i, int j, int index) {
      if (i + j == 1) return;  // μ10 = μ01 = 0 by definition in both
      INFO("moment " << i << ", " << j);
      const JetQ16& mine = centred[static_cast<std::size_t>(index)];
      const JetQ16& theirs = expanded[static_cast<std::size_t>(index)];
      CHECK(mine.a == theirs.a);
      for (int k = 0; k < 6; ++k) {
        CHECK(mine.v(k) == rounded_three_term_sum(jets, i, j, k));
        CHECK(std::abs(mine.v(k).raw() - theirs.v(k).raw()) <= 1);  // 1½ ulp of integers: 1
        if (!(mine.v(k) == theirs.v(k))) ++entries_off_the_expansion;
      }
    });
    CHECK(fixed::saturation_count() == 0);
  }
  // The expansion's two roundings do show: the comparison with the oracle is not vacuous.
  CHECK(entries_off_the_expansion > 0);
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
