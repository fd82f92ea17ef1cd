#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "vservo/common/point_moments.hpp"

using namespace vservo;

TEST_CASE("point_moments_equal_power_sums_for_any_count", "[moments]") {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  for (std::size_t count : {0u, 1u, 3u, 4u, 5u, 17u, 1000u}) {
    std::vector<double> x(count), y(count);
    for (std::size_t k = 0; k < count; ++k) {
      x[k] = u(rng);
      y[k] = u(rng);
    }
    const MomentSet<double> m = point_moments(x.data(), y.data(), count);
    CHECK(m.kind == MomentKind::discrete);
    for_each_moment(kMaxMomentOrder, [&](int i, int j, int) {
      double expected = 0.0;
      for (std::size_t k = 0; k < count; ++k) expected += std::pow(x[k], i) * std::pow(y[k], j);
      INFO("count " << count << " m" << i << j);
      CHECK(m(i, j) == Approx(expected).epsilon(1e-12).margin(1e-15));
    });
  }
}

TEST_CASE("point_moments_accumulate_in_batches", "[moments]") {
  std::vector<double> x{0.1, -0.2, 0.3, 0.05, 0.4}, y{0.2, 0.1, -0.3, 0.0, 0.25};
  const MomentSet<double> whole = point_moments(x.data(), y.data(), 5);
  MomentSet<double> parts = point_moments(x.data(), y.data(), 2);
  accumulate_point_moments(parts, x.data() + 2, y.data() + 2, 3);
  for (std::size_t k = 0; k < whole.m.size(); ++k) CHECK(parts.m[k] == Approx(whole.m[k]).epsilon(1e-14).margin(1e-16));
}

TEST_CASE("point_moments_in_float_match_double_to_float_precision", "[moments][float]") {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-0.5f, 0.5f);
  std::vector<float> xf(1000), yf(1000);
  std::vector<double> xd(1000), yd(1000);
  for (std::size_t k = 0; k < 1000; ++k) {
    xd[k] = xf[k] = u(rng);
    yd[k] = yf[k] = u(rng);
  }
  const auto mf = point_moments(xf.data(), yf.data(), 1000);
  const auto md = point_moments(xd.data(), yd.data(), 1000);
  // Sum of 1000 terms of magnitude <= |m|-scale: relative rounding ≲ 1000 ε_float in the worst case;
  // compare against the sum of absolute values to be robust to cancellation in odd moments.
  for_each_moment(kMaxMomentOrder, [&](int i, int j, int index) {
    double absolute = 0.0;
    for (std::size_t k = 0; k < 1000; ++k) absolute += std::abs(std::pow(xd[k], i) * std::pow(yd[k], j));
    CHECK(std::abs(static_cast<double>(mf.m[static_cast<std::size_t>(index)]) - md.m[static_cast<std::size_t>(index)]) <
          1000 * 1.2e-7 * absolute);
  });
}
