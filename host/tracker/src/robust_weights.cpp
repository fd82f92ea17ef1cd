#include "vservo/tracker/robust_weights.hpp"

#include <algorithm>
#include <cmath>

namespace vservo::tracker {

double median_of(std::vector<double>& values) {
  if (values.empty()) return 0.0;
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  const double upper = *middle;
  if (values.size() % 2 == 1) return upper;
  const double lower = *std::max_element(values.begin(), middle);
  return 0.5 * (lower + upper);
}

double tukey_weight(double normalised_residual) {
  const double r = std::abs(normalised_residual);
  if (r > 1.0) return 0.0;
  const double a = 1.0 - r * r;
  return a * a;
}

double tukey_weights(const std::vector<double>& residuals, double sigma_floor, std::vector<double>& weights,
                     std::vector<double>& scratch) {
  scratch.assign(residuals.begin(), residuals.end());
  const double median = median_of(scratch);
  for (std::size_t i = 0; i < residuals.size(); ++i) scratch[i] = std::abs(residuals[i] - median);
  const double sigma = std::max(kMadToSigma * median_of(scratch), sigma_floor);
  const double c = kTukeyConstant * sigma;
  weights.resize(residuals.size());
  for (std::size_t i = 0; i < residuals.size(); ++i) weights[i] = tukey_weight((residuals[i] - median) / c);
  return sigma;
}

}  // namespace vservo::tracker
