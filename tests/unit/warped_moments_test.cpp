// warped_moments against the exact moments of the warped region: a polygon maps to a polygon under
// a homography, so polygon_moments of the mapped vertices is the truth for dense regions, and the
// point moments of the mapped points for point sets. moments_in_frame against the moments of the
// shifted, scaled vertices.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "vservo/common/point_moments.hpp"
#include "vservo/common/polygon_moments.hpp"
#include "vservo/common/warped_moments.hpp"

using namespace vservo;

namespace {

struct Vertices {
  std::vector<double> x;
  std::vector<double> y;
};

// (x, y) → ((a x + b y + c)/w, (d x + e y + f)/w), w = g x + h y + 1.
Vertices warp(const HomographyEntries<double>& h, const Vertices& v) {
  Vertices out;
  for (std::size_t k = 0; k < v.x.size(); ++k) {
    const double w = h[6] * v.x[k] + h[7] * v.y[k] + 1.0;
    out.x.push_back((h[0] * v.x[k] + h[1] * v.y[k] + h[2]) / w);
    out.y.push_back((h[3] * v.x[k] + h[4] * v.y[k] + h[5]) / w);
  }
  return out;
}

// A non-convex hexagon about 4 × 3 cm at 0.5 m in normalised coordinates (x, y of order 0.1), off
// the optical axis like a small object seen near the image centre.
Vertices small_polygon() {
  Vertices v{{-0.04, 0.01, 0.05, 0.03, 0.00, -0.03}, {-0.03, -0.035, -0.01, 0.03, 0.01, 0.025}};
  for (double& x : v.x) x += 0.06;
  for (double& y : v.y) y -= 0.03;
  return v;
}

Vertices small_points() {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  Vertices v;
  for (int k = 0; k < 9; ++k) {
    v.x.push_back(0.04 + u(rng));
    v.y.push_back(-0.02 + 0.7 * u(rng));
  }
  return v;
}

// Homographies near identity (H22 = 1): a few-percent affine part and perspective entries up to
// 0.3, which over the regions above keeps ε = max |g x + h y| below 0.04.
std::vector<HomographyEntries<double>> near_identity_homographies() {
  return {{1.02, 0.03, 0.01, -0.02, 0.98, -0.015, 0.10, -0.05},
          {0.97, -0.05, -0.02, 0.04, 1.03, 0.02, -0.20, 0.15},
          {1.05, 0.02, 0.03, 0.01, 0.95, 0.01, 0.30, 0.20},
          {0.99, 0.10, 0.00, -0.10, 0.99, 0.00, -0.25, -0.30}};
}

// The binomial series of w^−n = (1 + s)^−n, s = g x + h y, summed to k = K − 1, misses
// Σ_{k>=K} C(n+k−1, k) |s|^k <= C(n+K−1, K) ε^K / (1 − ε)^(n+K) for |s| <= ε < 1 (the Lagrange
// remainder of the K-th order Taylor expansion). warped_moments keeps p + q + k <= 6, so K = 7 − (p + q).
double series_tail(int n, int order, double epsilon) {
  const int first_dropped = kMaxMomentOrder + 1 - order;
  double c = 1.0;  // C(n + K − 1, K)
  for (int k = 1; k <= first_dropped; ++k) c *= static_cast<double>(n + k - 1) / k;
  return c * std::pow(epsilon, first_dropped) / std::pow(1.0 - epsilon, n + first_dropped);
}

double max_abs_perspective(const HomographyEntries<double>& h, const Vertices& v) {
  double e = 0.0;  // a linear function is extreme at a vertex of the polygon (or at one of the points)
  for (std::size_t k = 0; k < v.x.size(); ++k) e = std::max(e, std::abs(h[6] * v.x[k] + h[7] * v.y[k]));
  return e;
}

// Max over the vertices of |a x + b y + c| and |d x + e y + f|, the numerators of x' and y'.
std::pair<double, double> max_abs_numerators(const HomographyEntries<double>& h, const Vertices& v) {
  double mx = 0.0, my = 0.0;
  for (std::size_t k = 0; k < v.x.size(); ++k) {
    mx = std::max(mx, std::abs(h[0] * v.x[k] + h[1] * v.y[k] + h[2]));
    my = std::max(my, std::abs(h[3] * v.x[k] + h[4] * v.y[k] + h[5]));
  }
  return {mx, my};
}

double determinant(const HomographyEntries<double>& h) {
  return h[0] * (h[4] - h[5] * h[7]) - h[1] * (h[3] - h[5] * h[6]) + h[2] * (h[3] * h[7] - h[4] * h[6]);
}

}  // namespace

TEST_CASE("warped_moments_of_polygon_match_exact_moments_within_series_tail", "[moments][warp]") {
  // m'_pq = det H ∫ X^p Y^q w^−(p+q+3): the truncation error is at most |det H| · tail(n = p+q+3) ·
  // ∫ |X|^p |Y|^q <= |det H| · tail · m00 · max|X|^p · max|Y|^q. Over these regions ε <= 0.04, so
  // the bound runs from 1e-12 … 1e-9 of the moment's scale at order 0 (K = 7) to ~1e-3 at order 4
  // (K = 3, C(9, 3) = 84); rounding (1e-15 of the scale) is added. The errors measured are at most
  // 0.09 of the bound, so one series term missing (error ~ ε^(K−1), 1/ε > 25 times larger) breaks it.
  const Vertices region = small_polygon();
  const MomentSet<double> m = polygon_moments(region.x.data(), region.y.data(), region.x.size());
  for (const auto& h : near_identity_homographies()) {
    const Vertices mapped = warp(h, region);
    const MomentSet<double> exact = polygon_moments(mapped.x.data(), mapped.y.data(), mapped.x.size());
    const auto predicted = warped_moments(h, m);
    const double epsilon = max_abs_perspective(h, region);
    REQUIRE(epsilon < 0.04);
    const auto [mx, my] = max_abs_numerators(h, region);
    for_each_moment(kWarpedOrder, [&](int p, int q, int index) {
      const double scale = std::abs(determinant(h)) * m(0, 0) * std::pow(mx, p) * std::pow(my, q);
      const double bound = scale * (series_tail(p + q + 3, p + q, epsilon) + 1e-15);
      INFO("H[6..7] = " << h[6] << ", " << h[7] << "  m'" << p << q);
      CHECK(std::abs(predicted[static_cast<std::size_t>(index)] - exact(p, q)) <= bound);
    });
  }
}

TEST_CASE("warped_moments_of_point_set_match_moments_of_mapped_points_within_series_tail", "[moments][warp]") {
  // m'_pq = Σ X^p Y^q w^−(p+q): per point the error is |X^p Y^q| · tail(n = p+q), tail as above;
  // summed over the points. Order 0 (n = 0) is exact: the count does not change.
  const Vertices points = small_points();
  const MomentSet<double> m = point_moments(points.x.data(), points.y.data(), points.x.size());
  REQUIRE(m.kind == MomentKind::discrete);
  for (const auto& h : near_identity_homographies()) {
    const Vertices mapped = warp(h, points);
    const MomentSet<double> exact = point_moments(mapped.x.data(), mapped.y.data(), mapped.x.size());
    const auto predicted = warped_moments(h, m);
    const double epsilon = max_abs_perspective(h, points);
    REQUIRE(epsilon < 0.04);
    for_each_moment(kWarpedOrder, [&](int p, int q, int index) {
      double weight = 0.0;  // Σ |X|^p |Y|^q
      for (std::size_t k = 0; k < points.x.size(); ++k) {
        weight += std::pow(std::abs(h[0] * points.x[k] + h[1] * points.y[k] + h[2]), p) *
                  std::pow(std::abs(h[3] * points.x[k] + h[4] * points.y[k] + h[5]), q);
      }
      const double bound = weight * (series_tail(p + q, p + q, epsilon) + 1e-15);
      INFO("H[6..7] = " << h[6] << ", " << h[7] << "  m'" << p << q);
      CHECK(std::abs(predicted[static_cast<std::size_t>(index)] - exact(p, q)) <= bound);
    });
    CHECK(predicted[0] == exact(0, 0));
  }
}

TEST_CASE("warped_moments_error_shrinks_at_the_truncation_order", "[moments][warp]") {
  // Halving (g, h) halves ε, so the error of an order-(p+q) moment, led by the first dropped term
  // ε^K with K = 7 − (p+q), is divided by ≈ 2^K: 128 for the area, 8 for order 4. The next term of the
  // series is ε (n+K)/(K+1) ≲ 0.1 of the leading one, and halving changes that ratio by as much, so
  // the measured ratio is asserted within 25% of 2^K. Orders whose leading term is orders of magnitude
  // above rounding only: m00 and the five order-4 moments.
  const Vertices region = small_polygon();
  const MomentSet<double> m = polygon_moments(region.x.data(), region.y.data(), region.x.size());
  HomographyEntries<double> h{1.02, 0.03, 0.01, -0.02, 0.98, -0.015, 0.30, 0.20};
  HomographyEntries<double> half = h;
  half[6] /= 2;
  half[7] /= 2;
  auto error = [&](const HomographyEntries<double>& hh, int p, int q) {
    const Vertices mapped = warp(hh, region);
    const MomentSet<double> exact = polygon_moments(mapped.x.data(), mapped.y.data(), mapped.x.size());
    return std::abs(warped_moments(hh, m)[static_cast<std::size_t>(moment_index(p, q))] - exact(p, q));
  };
  const std::vector<std::pair<int, int>> checked{{0, 0}, {4, 0}, {3, 1}, {2, 2}, {1, 3}, {0, 4}};
  for (const auto& [p, q] : checked) {
    const double expected_ratio = std::pow(2.0, kMaxMomentOrder + 1 - (p + q));
    INFO("m'" << p << q << " errors " << error(h, p, q) << " → " << error(half, p, q));
    CHECK(error(h, p, q) / error(half, p, q) == Approx(expected_ratio).epsilon(0.25));
  }
}

TEST_CASE("warped_moments_are_exact_for_affine_maps", "[moments][warp]") {
  // g = h = 0: w = 1 and every series stops at k = 0, so the prediction is the exact moment of the
  // affinely mapped polygon, to rounding (1e-13 of the moment's scale, m00 · max|X|^p · max|Y|^q).
  const Vertices region = small_polygon();
  const MomentSet<double> m = polygon_moments(region.x.data(), region.y.data(), region.x.size());
  const HomographyEntries<double> h{1.1, -0.2, 0.05, 0.3, 0.9, -0.02, 0.0, 0.0};
  const Vertices mapped = warp(h, region);
  const MomentSet<double> exact = polygon_moments(mapped.x.data(), mapped.y.data(), mapped.x.size());
  const auto predicted = warped_moments(h, m);
  const auto [mx, my] = max_abs_numerators(h, region);
  for_each_moment(kWarpedOrder, [&](int p, int q, int index) {
    INFO("m'" << p << q);
    CHECK(std::abs(predicted[static_cast<std::size_t>(index)] - exact(p, q)) <=
          1e-13 * exact(0, 0) * std::pow(mx, p) * std::pow(my, q));
  });

  // The identity returns the region's own moments.
  const auto same = warped_moments(HomographyEntries<double>{1, 0, 0, 0, 1, 0, 0, 0}, m);
  for_each_moment(kWarpedOrder, [&](int p, int q, int index) { CHECK(same[static_cast<std::size_t>(index)] == m(p, q)); });
}

TEST_CASE("moments_in_frame_equal_moments_of_shifted_scaled_vertices", "[moments][warp]") {
  // x' = (x − x0)/r: the same polygon with its vertices moved, so polygon_moments of the moved
  // vertices is the truth; in the centroid frame with r = √m00 (the estimator's frame) the moments
  // are of order 1, and the shift's binomial sums cancel at most ~1e3 (|x0|/r ≈ 2 raised to order 6
  // with binomial weights): 1e-11 relative to the order's scale r'^(i+j) m'00 is rounding.
  const Vertices region = small_polygon();
  const MomentSet<double> m = polygon_moments(region.x.data(), region.y.data(), region.x.size());
  const double x0 = m(1, 0) / m(0, 0), y0 = m(0, 1) / m(0, 0), r = std::sqrt(m(0, 0));
  for (const auto& [fx, fy, fr] : {std::tuple{x0, y0, r}, std::tuple{0.02, -0.1, 0.37}}) {
    Vertices moved;
    double radius = 0.0;
    for (std::size_t k = 0; k < region.x.size(); ++k) {
      moved.x.push_back((region.x[k] - fx) / fr);
      moved.y.push_back((region.y[k] - fy) / fr);
      radius = std::max(radius, std::hypot(moved.x.back(), moved.y.back()));
    }
    const MomentSet<double> exact = polygon_moments(moved.x.data(), moved.y.data(), moved.x.size());
    const MomentSet<double> framed = moments_in_frame(m, fx, fy, fr);
    CHECK(framed.kind == MomentKind::dense);
    for_each_moment(kMaxMomentOrder, [&](int i, int j, int) {
      INFO("frame (" << fx << ", " << fy << ", " << fr << ") m" << i << j);
      CHECK(std::abs(framed(i, j) - exact(i, j)) <= 1e-11 * exact(0, 0) * std::pow(radius, i + j));
    });
  }
  CHECK(moments_in_frame(m, x0, y0, r)(0, 0) == Approx(1.0).epsilon(1e-14));
}

TEST_CASE("moments_in_frame_of_points_scale_without_area_element", "[moments][warp]") {
  // Points: m'_ij = Σ x'^i y'^j, r^−(i+j) with no area factor; m00 stays the count. Same rounding
  // argument as for the polygon.
  const Vertices points = small_points();
  const MomentSet<double> m = point_moments(points.x.data(), points.y.data(), points.x.size());
  const double x0 = 0.03, y0 = -0.01, r = 0.05;
  Vertices moved;
  double radius = 0.0;
  for (std::size_t k = 0; k < points.x.size(); ++k) {
    moved.x.push_back((points.x[k] - x0) / r);
    moved.y.push_back((points.y[k] - y0) / r);
    radius = std::max(radius, std::hypot(moved.x.back(), moved.y.back()));
  }
  const MomentSet<double> exact = point_moments(moved.x.data(), moved.y.data(), moved.x.size());
  const MomentSet<double> framed = moments_in_frame(m, x0, y0, r);
  CHECK(framed.kind == MomentKind::discrete);
  CHECK(framed(0, 0) == Approx(static_cast<double>(points.x.size())).epsilon(1e-15));
  for_each_moment(kMaxMomentOrder, [&](int i, int j, int) {
    INFO("m" << i << j);
    CHECK(std::abs(framed(i, j) - exact(i, j)) <= 1e-11 * exact(0, 0) * std::pow(radius, i + j));
  });
}
