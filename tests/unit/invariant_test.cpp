// The invariants are invariant: image translation, rotation about the optical axis and scale leave
// c1…c10, P_x, P_y unchanged, for dense regions and point sets. s_x, s_y are invariant to
// translation and scale, and turn by −θ when the image turns by θ (they are built from a
// third-order term of angular frequency 3 and a second-order term of frequency 4).
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "planar_scene.hpp"
#include "vservo/core/invariant.hpp"

using namespace vservo;

namespace {

struct Similarity {
  double angle, scale, tx, ty;
};

MomentSet<double> transformed_moments(const std::vector<Eigen::Vector2d>& shape, const Similarity& t, MomentKind kind) {
  std::vector<double> x, y;
  const double c = std::cos(t.angle), s = std::sin(t.angle);
  for (const auto& p : shape) {
    x.push_back(t.scale * (c * p.x() - s * p.y()) + t.tx);
    y.push_back(t.scale * (s * p.x() + c * p.y()) + t.ty);
  }
  return kind == MomentKind::dense ? polygon_moments(x.data(), y.data(), x.size())
                                   : point_moments(x.data(), y.data(), x.size());
}

double invariant_value(Invariant k, const MomentSet<double>& m) {
  const auto mu = centred_moments(m.m, kMaxInteractionOrder);
  const Ratio<double> r = invariant_ratio(k, mu, m.m[0]);
  return r.numerator / r.denominator;
}

const Similarity kMotions[] = {{0.0, 1.0, 0.3, -0.2}, {0.7, 1.0, 0.0, 0.0}, {-2.5, 1.0, 0.1, 0.1},
                               {0.0, 1.8, 0.0, 0.0},  {1.3, 0.4, -0.2, 0.05}};

void check_rotation_invariant(Invariant k, const std::vector<Eigen::Vector2d>& shape, MomentKind kind) {
  const double reference = invariant_value(k, transformed_moments(shape, {0.0, 1.0, 0.0, 0.0}, kind));
  for (const auto& t : kMotions) {
    const double moved = invariant_value(k, transformed_moments(shape, t, kind));
    INFO(invariant_name(k) << " angle " << t.angle << " scale " << t.scale);
    // Rounding only: the centred moments come from raw moments, and the expansion of an order-n
    // moment of a small object far from the image centre cancels about (1 + |xg|/size)^n of its
    // digits (here up to ~10^6 at order 5: scale 0.4, offset 0.2). A wrong term in an invariant
    // changes it by O(1), far above either bound.
    const double tolerance = invariant_order(k) <= 4 ? 1e-9 : 1e-7;
    CHECK(moved == Approx(reference).epsilon(tolerance).margin(1e-12));
  }
}

}  // namespace

TEST_CASE("rotation_invariants_are_invariant_to_translation_rotation_and_scale", "[invariants]") {
  std::mt19937 rng(23);
  const auto polygon = test::complex_shape();
  const auto points = test::random_points(rng, 30, 0.1);
  for (int k = 0; k < kInvariantCount; ++k) {
    const auto kind = static_cast<Invariant>(k);
    if (kind == Invariant::sx || kind == Invariant::sy) continue;
    check_rotation_invariant(kind, polygon, MomentKind::dense);
    check_rotation_invariant(kind, points, MomentKind::discrete);
  }
}

TEST_CASE("sx_sy_are_invariant_to_translation_and_scale_and_turn_against_the_image", "[invariants]") {
  std::mt19937 rng(29);
  const std::vector<Eigen::Vector2d> shapes[] = {test::complex_shape(), test::random_points(rng, 30, 0.1)};
  const MomentKind kinds[] = {MomentKind::dense, MomentKind::discrete};
  for (int c = 0; c < 2; ++c) {
    const auto m0 = transformed_moments(shapes[c], {0.0, 1.0, 0.0, 0.0}, kinds[c]);
    const double sx0 = invariant_value(Invariant::sx, m0), sy0 = invariant_value(Invariant::sy, m0);
    REQUIRE(std::hypot(sx0, sy0) > 1e-3);
    for (const auto& t : kMotions) {
      const auto m = transformed_moments(shapes[c], t, kinds[c]);
      const double expected_x = std::cos(t.angle) * sx0 + std::sin(t.angle) * sy0;  // turned by −θ
      const double expected_y = -std::sin(t.angle) * sx0 + std::cos(t.angle) * sy0;
      INFO("case " << c << " angle " << t.angle << " scale " << t.scale);
      CHECK(invariant_value(Invariant::sx, m) == Approx(expected_x).epsilon(1e-9).margin(1e-12));
      CHECK(invariant_value(Invariant::sy, m) == Approx(expected_y).epsilon(1e-9).margin(1e-12));
    }
  }
}

TEST_CASE("invariants_read_no_moment_above_their_order", "[invariants]") {
  // Perturbing every centred moment above an invariant's order leaves it unchanged.
  const auto m = transformed_moments(test::complex_shape(), {0.2, 1.0, 0.1, 0.0}, MomentKind::dense);
  const auto mu = centred_moments(m.m, kMaxInteractionOrder);
  for (int k = 0; k < kInvariantCount; ++k) {
    const auto kind = static_cast<Invariant>(k);
    auto perturbed = mu;
    for_each_moment(kMaxMomentOrder, [&](int i, int j, int index) {
      if (i + j > invariant_order(kind)) perturbed[static_cast<std::size_t>(index)] *= 1.5;
    });
    const Ratio<double> a = invariant_ratio(kind, mu, m.m[0]), b = invariant_ratio(kind, perturbed, m.m[0]);
    INFO(invariant_name(kind));
    CHECK(b.numerator / b.denominator == a.numerator / a.denominator);
  }
}
