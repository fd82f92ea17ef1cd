// Exact polygon moments against closed forms: rectangles (any order), triangles, ellipses (as the
// limit of inscribed polygons), and the reversal and translation properties.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "planar_scene.hpp"
#include "vservo/common/centred_moments.hpp"
#include "vservo/common/polygon_moments.hpp"

using namespace vservo;

namespace {

// ∬ over [x0,x1]×[y0,y1] of x^p y^q = (x1^(p+1) − x0^(p+1)) (y1^(q+1) − y0^(q+1)) / ((p+1)(q+1))
double rectangle_moment(double x0, double x1, double y0, double y1, int p, int q) {
  return (std::pow(x1, p + 1) - std::pow(x0, p + 1)) * (std::pow(y1, q + 1) - std::pow(y0, q + 1)) /
         ((p + 1) * (q + 1));
}

// Axis-aligned ellipse with semi-axes (a, b) at the origin: a^(p+1) b^(q+1) ∬_disc u^p v^q, and over
// the unit disc ∬ u^(2k) v^(2l) = Γ(k+½) Γ(l+½) / Γ(k+l+2), odd powers vanish.
double ellipse_moment(double a, double b, int p, int q) {
  if (p % 2 != 0 || q % 2 != 0) return 0.0;
  const double k = p / 2, l = q / 2;
  return std::pow(a, p + 1) * std::pow(b, q + 1) * std::tgamma(k + 0.5) * std::tgamma(l + 0.5) / std::tgamma(k + l + 2);
}

MomentSet<double> of(const std::vector<double>& x, const std::vector<double>& y) {
  return polygon_moments(x.data(), y.data(), x.size());
}

}  // namespace

TEST_CASE("polygon_moments_match_rectangle_closed_form_at_every_order", "[moments]") {
  const double x0 = -0.13, x1 = 0.21, y0 = 0.05, y1 = 0.32;
  const MomentSet<double> m = of({x0, x1, x1, x0}, {y0, y0, y1, y1});
  CHECK(m.kind == MomentKind::dense);
  for_each_moment(kMaxMomentOrder, [&](int p, int q, int) {
    INFO("m" << p << q);
    CHECK(m(p, q) == Approx(rectangle_moment(x0, x1, y0, y1, p, q)).epsilon(1e-12).margin(1e-18));
  });
}

TEST_CASE("polygon_moments_do_not_depend_on_vertex_order", "[moments]") {
  const MomentSet<double> ccw = of({0.0, 0.3, 0.1}, {0.0, 0.05, 0.2});
  const MomentSet<double> cw = of({0.1, 0.3, 0.0}, {0.2, 0.05, 0.0});
  for (std::size_t k = 0; k < ccw.m.size(); ++k) CHECK(cw.m[k] == Approx(ccw.m[k]).epsilon(1e-13).margin(1e-18));
  CHECK(ccw(0, 0) == Approx(0.5 * (0.3 * 0.2 - 0.1 * 0.05)));  // triangle area by the cross product
}

TEST_CASE("polygon_moments_of_unit_triangle_match_integrals", "[moments]") {
  // Triangle (0,0), (1,0), (0,1): ∬ x^p y^q = p! q! / (p+q+2)!
  const MomentSet<double> m = of({0.0, 1.0, 0.0}, {0.0, 0.0, 1.0});
  for_each_moment(kMaxMomentOrder, [&](int p, int q, int) {
    const double expected = std::tgamma(p + 1) * std::tgamma(q + 1) / std::tgamma(p + q + 3);
    CHECK(m(p, q) == Approx(expected).epsilon(1e-12));
  });
}

TEST_CASE("inscribed_polygons_converge_to_ellipse_moments", "[moments]") {
  // A regular N-gon inscribed in the ellipse misses a relative area 1 − N sin(2π/N)/(2π) ≈ 2π²/(3N²);
  // a moment of order p + q weighs the missing rim by radius^(p+q), giving (p+q+2) π²/(3N²) to
  // leading order. Quadrupling N divides the error by 16.
  const double a = 0.2, b = 0.12;
  auto ellipse_polygon = [&](int n) {
    std::vector<double> x, y;
    for (int k = 0; k < n; ++k) {
      x.push_back(a * std::cos(2 * M_PI * k / n));
      y.push_back(b * std::sin(2 * M_PI * k / n));
    }
    return of(x, y);
  };
  const MomentSet<double> coarse = ellipse_polygon(1024), fine = ellipse_polygon(4096);
  for_each_moment(kMaxMomentOrder, [&](int p, int q, int) {
    const double exact = ellipse_moment(a, b, p, q);
    INFO("m" << p << q);
    if (exact == 0.0) {
      CHECK(std::abs(fine(p, q)) < 1e-15);
      return;
    }
    const double err_coarse = std::abs(coarse(p, q) - exact) / exact;
    const double err_fine = std::abs(fine(p, q) - exact) / exact;
    CHECK(err_fine == Approx((p + q + 2) * M_PI * M_PI / (3.0 * 4096.0 * 4096.0)).epsilon(0.01));
    CHECK(err_coarse / err_fine == Approx(16.0).epsilon(0.01));
  });
}

TEST_CASE("centred_moments_are_invariant_to_translation", "[moments]") {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 10; ++trial) {
    const auto poly = test::random_polygon(rng, 9, 0.2);
    std::vector<double> x, y, xs, ys;
    for (const auto& p : poly) {
      x.push_back(p.x());
      y.push_back(p.y());
      xs.push_back(p.x() + 0.31);
      ys.push_back(p.y() - 0.17);
    }
    const auto mu = centred_moments(of(x, y).m, kMaxMomentOrder);
    const auto mu_shifted = centred_moments(of(xs, ys).m, kMaxMomentOrder);
    for_each_moment(kMaxMomentOrder, [&](int i, int j, int index) {
      INFO("mu" << i << j);
      const auto k = static_cast<std::size_t>(index);
      // Scale of the moments of this order, to judge rounding: area · radius^(i+j).
      const double scale = mu[0] * std::pow(0.2, i + j);
      CHECK(std::abs(mu_shifted[k] - mu[k]) < 1e-11 * scale);
    });
  }
}

TEST_CASE("centred_moments_of_rectangle_match_closed_form", "[moments]") {
  // Centred rectangle of size w × h: μ_pq = w^(p+1) h^(q+1) / ((p+1)(q+1) 2^(p+q)) for even p, q.
  const double w = 0.3, h = 0.1, cx = 0.4, cy = -0.2;
  const auto m = of({cx - w / 2, cx + w / 2, cx + w / 2, cx - w / 2}, {cy - h / 2, cy - h / 2, cy + h / 2, cy + h / 2});
  const auto mu = centred_moments(m.m, kMaxMomentOrder);
  for_each_moment(kMaxMomentOrder, [&](int p, int q, int index) {
    const double expected = (p % 2 || q % 2) ? 0.0 : std::pow(w, p + 1) * std::pow(h, q + 1) / ((p + 1) * (q + 1) * std::pow(2, p + q));
    INFO("mu" << p << q);
    CHECK(mu[static_cast<std::size_t>(index)] == Approx(expected).epsilon(1e-9).margin(1e-14));
  });
}
