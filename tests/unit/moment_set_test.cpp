#include <catch2/catch.hpp>

#include "vservo/common/binomial.hpp"
#include "vservo/common/moment_set.hpp"

using namespace vservo;

TEST_CASE("moment_index_orders_moments_by_total_order", "[moments]") {
  int expected = 0;
  for (int n = 0; n <= kMaxMomentOrder; ++n) {
    for (int j = 0; j <= n; ++j) CHECK(moment_index(n - j, j) == expected++);
  }
  CHECK(expected == kMomentCount);
  CHECK(moment_count(3) == 10);
}

TEST_CASE("for_each_moment_visits_every_moment_once_in_index_order", "[moments]") {
  int visits = 0;
  for_each_moment(kMaxMomentOrder, [&](int i, int j, int index) {
    CHECK(index == visits);
    CHECK(moment_index(i, j) == index);
    ++visits;
  });
  CHECK(visits == 28);
}

TEST_CASE("moment_set_reads_negative_indices_as_zero", "[moments]") {
  MomentSet<double> m;
  for (std::size_t k = 0; k < m.m.size(); ++k) m.m[k] = static_cast<double>(k + 1);
  CHECK(m(-1, 2) == 0.0);
  CHECK(m(3, -1) == 0.0);
  CHECK(m(2, 1) == static_cast<double>(moment_index(2, 1) + 1));
}

TEST_CASE("binomial_table_matches_pascal_rule", "[moments]") {
  for (int n = 1; n <= kMaxBinomialN; ++n) {
    for (int k = 1; k < n; ++k) CHECK(binomial(n, k) == binomial(n - 1, k - 1) + binomial(n - 1, k));
    CHECK(binomial(n, 0) == 1);
    CHECK(binomial(n, n) == 1);
  }
  CHECK(binomial(5, 7) == 0);
}
