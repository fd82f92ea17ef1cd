// The multiversioned host build of the discrete moments gives the portable core's results: the
// same sums, reassociated only by FMA contraction (a relative 1e-15 of the absolute sum).
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include <Eigen/Core>

#include "vservo/common/point_moments.hpp"
#include "vservo/host/fast_point_moments.hpp"

using namespace vservo;

TEMPLATE_TEST_CASE("fast_point_moments_equal_portable_point_moments", "[host][moments]", double, float) {
  using S = TestType;
  std::mt19937 rng(61);
  std::uniform_real_distribution<double> u(-0.6, 0.6);
  for (std::size_t count : {0u, 1u, 7u, 1000u, 1003u}) {
    std::vector<S> x(count), y(count);
    for (std::size_t k = 0; k < count; ++k) {
      x[k] = static_cast<S>(u(rng));
      y[k] = static_cast<S>(u(rng));
    }
    const MomentSet<S> portable = point_moments(x.data(), y.data(), count);
    const MomentSet<S> fast = fast_point_moments(x.data(), y.data(), count);
    CHECK(fast.kind == MomentKind::discrete);
    for_each_moment(kMaxMomentOrder, [&](int i, int j, int index) {
      double absolute = 0.0;
      for (std::size_t k = 0; k < count; ++k) absolute += std::abs(std::pow(double(x[k]), i) * std::pow(double(y[k]), j));
      const auto q = static_cast<std::size_t>(index);
      INFO("count " << count << " m" << i << j);
      CHECK(std::abs(double(fast.m[q]) - double(portable.m[q])) <= 16 * double(Eigen::NumTraits<S>::epsilon()) * absolute);
    });
  }
}
