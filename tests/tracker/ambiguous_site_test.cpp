// A site is ambiguous exactly when a self-hidden edge point falls inside its mask footprint, along
// and across the edge; the footprint of the 5×5 masks is 3 px.
#include <catch2/catch.hpp>

#include "vservo/tracker/ambiguous_site.hpp"

using namespace vservo::tracker;

TEST_CASE("site_next_to_a_self_hidden_edge_is_ambiguous") {
  const Eigen::Vector2d pixel(100.0, 50.0);
  const Eigen::Vector2d direction(1.0, 0.0);
  const Eigen::Vector2d normal(0.0, 1.0);
  const double d = ambiguity_distance_px(5);
  CHECK(d == 3.0);
  // A hidden edge 1.5 px below, running alongside: inside the footprint.
  CHECK(site_is_ambiguous(pixel, direction, normal, {{99.0, 51.5}, {101.0, 51.5}}, d));
  // 3.5 px away across the edge: outside.
  CHECK_FALSE(site_is_ambiguous(pixel, direction, normal, {{100.0, 53.5}}, d));
  // On the line but 4 px along it (another site's business): outside.
  CHECK_FALSE(site_is_ambiguous(pixel, direction, normal, {{104.0, 50.0}}, d));
  // No hidden edges at all (any convex object): never ambiguous.
  CHECK_FALSE(site_is_ambiguous(pixel, direction, normal, {}, d));
}

TEST_CASE("ambiguity_follows_the_edge_direction") {
  // The same offsets in the frame of an edge at 45°.
  const Eigen::Vector2d pixel(0.0, 0.0);
  const Eigen::Vector2d direction = Eigen::Vector2d(1.0, 1.0).normalized();
  const Eigen::Vector2d normal(-direction.y(), direction.x());
  CHECK(site_is_ambiguous(pixel, direction, normal, {pixel + 2.0 * normal + 1.0 * direction}, 3.0));
  CHECK_FALSE(site_is_ambiguous(pixel, direction, normal, {pixel + 3.2 * normal}, 3.0));
  CHECK_FALSE(site_is_ambiguous(pixel, direction, normal, {pixel - 3.2 * direction}, 3.0));
}
