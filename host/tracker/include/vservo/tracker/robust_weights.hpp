// Robust weights of iteratively reweighted least squares (Comport et al. 2006, §3.3; ViSP's
// vpRobust): Tukey's biweight w(r) = (1 − (r/c)²)² for |r| ≤ c, else 0, with c = 4.6851 σ, on
// residuals centred on their median; the scale σ = 1.4826 · MAD (median absolute deviation,
// consistent with a Gaussian's standard deviation), never below a floor so that near-perfect
// data do not make every small residual an outlier.
#pragma once

#include <vector>

namespace vservo::tracker {

inline constexpr double kTukeyConstant = 4.6851;  // 95% efficiency at the Gaussian
inline constexpr double kMadToSigma = 1.4826;     // 1 / Φ⁻¹(3/4)

double median_of(std::vector<double>& values);  // reorders `values`; 0 for an empty vector

double tukey_weight(double normalised_residual);  // r / c → w

// Weights for `residuals` (same size, written to `weights`); returns the σ used. `scratch` is
// working memory reused across calls.
double tukey_weights(const std::vector<double>& residuals, double sigma_floor, std::vector<double>& weights,
                     std::vector<double>& scratch);

}  // namespace vservo::tracker
