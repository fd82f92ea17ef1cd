// Tukey weights with a MAD scale and its floor.
#include <random>

#include <catch2/catch.hpp>

#include "vservo/tracker/robust_weights.hpp"

using namespace vservo::tracker;

TEST_CASE("median_of_odd_and_even_sets") {
  std::vector<double> odd = {5, 1, 3};
  REQUIRE(median_of(odd) == 3.0);
  std::vector<double> even = {4, 1, 3, 2};
  REQUIRE(median_of(even) == 2.5);
  std::vector<double> none;
  REQUIRE(median_of(none) == 0.0);
}

TEST_CASE("tukey_weight_is_the_biweight_and_zero_beyond_c") {
  REQUIRE(tukey_weight(0.0) == 1.0);
  REQUIRE(tukey_weight(0.5) == Approx(0.5625));  // (1 − 0.25)²
  REQUIRE(tukey_weight(-0.5) == Approx(0.5625));
  REQUIRE(tukey_weight(1.0) == 0.0);
  REQUIRE(tukey_weight(1.5) == 0.0);
}

TEST_CASE("mad_scale_estimates_gaussian_sigma_and_rejects_gross_outliers") {
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.01);
  std::vector<double> residuals;
  for (int i = 0; i < 7000; ++i) residuals.push_back(noise(rng));
  for (int i = 0; i < 3000; ++i) residuals.push_back(1.0 + noise(rng));  // 30% far outliers
  std::vector<double> weights, scratch;
  const double sigma = tukey_weights(residuals, 1e-6, weights, scratch);
  // 30% outliers on one side inflate the MAD of the inliers' σ = 0.01: the median shifts into the
  // inliers' right tail (0.52σ) and the MAD to about 1.5σ; the scale stays of the inliers' order,
  // far below the outliers' distance 1.0 = 100σ.
  REQUIRE(sigma > 0.008);
  REQUIRE(sigma < 0.03);
  for (int i = 7000; i < 10000; ++i) REQUIRE(weights[static_cast<std::size_t>(i)] == 0.0);
  int strong = 0;
  for (int i = 0; i < 7000; ++i) strong += weights[static_cast<std::size_t>(i)] > 0.5 ? 1 : 0;
  REQUIRE(strong > 6000);
}

TEST_CASE("mad_scale_without_outliers_is_the_standard_deviation") {
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, 0.02);
  std::vector<double> residuals;
  for (int i = 0; i < 20000; ++i) residuals.push_back(noise(rng));
  std::vector<double> weights, scratch;
  // 1.4826 MAD is consistent for σ; with 20000 samples its standard error is about 1%, so 5%.
  REQUIRE(tukey_weights(residuals, 1e-6, weights, scratch) == Approx(0.02).epsilon(0.05));
}

TEST_CASE("scale_floor_keeps_exact_data_inliers") {
  std::vector<double> residuals(50, 0.0);
  residuals[0] = 1e-4;  // a tiny residual among perfect ones: MAD = 0
  std::vector<double> weights, scratch;
  REQUIRE(tukey_weights(residuals, 1e-3, weights, scratch) == 1e-3);
  REQUIRE(weights[0] > 0.99);
}
