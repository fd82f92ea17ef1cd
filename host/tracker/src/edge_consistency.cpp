#include "vservo/tracker/edge_consistency.hpp"

#include <algorithm>
#include <numeric>

#include <Eigen/Cholesky>

namespace vservo::tracker {
namespace {

using Matrix6 = Eigen::Matrix<double, 6, 6>;
using Vector6 = Eigen::Matrix<double, 6, 1>;
using Row = Eigen::Matrix<double, 1, 6>;

// χ² of one group (indices `group`), given the full information H of the robust pose.
double group_chi2(const std::vector<std::size_t>& group, const std::vector<double>& e, const std::vector<Row>& rows,
                  const std::vector<double>& weights, const std::vector<double>& positions, const Matrix6& h,
                  double sigma) {
  Matrix6 h_group = Matrix6::Zero();
  Vector6 g_group = Vector6::Zero();
  double lo = positions[group.front()];
  double hi = lo;
  double sum_w2 = 0.0;
  for (std::size_t i : group) {
    const double w2 = weights[i] * weights[i];
    h_group.noalias() += w2 * rows[i].transpose() * rows[i];
    g_group.noalias() += w2 * e[i] * rows[i].transpose();
    lo = std::min(lo, positions[i]);
    hi = std::max(hi, positions[i]);
    sum_w2 += w2;
  }
  // Less weight than one inlier site: Tukey has already removed the group's influence.
  if (!(hi > lo) || sum_w2 < 1.0) return 0.0;
  const Eigen::LDLT<Matrix6> others(h - h_group);
  if (others.info() != Eigen::Success || !(others.vectorD().minCoeff() > 0.0)) return 0.0;  // the others alone see no pose
  const Vector6 v = others.solve(g_group);  // the pose of the other features, from the robust one
  // Weighted fit of e + L v ≈ a + b s, s ∈ [−1, 1] along the group.
  Eigen::Matrix2d normal = Eigen::Matrix2d::Zero();
  Eigen::Vector2d rhs = Eigen::Vector2d::Zero();
  Eigen::Matrix<double, 2, 6> a_rows = Eigen::Matrix<double, 2, 6>::Zero();
  for (std::size_t i : group) {
    const double w2 = weights[i] * weights[i];
    const Eigen::Vector2d x(1.0, (2.0 * positions[i] - lo - hi) / (hi - lo));
    normal.noalias() += w2 * x * x.transpose();
    rhs += w2 * (e[i] + rows[i].dot(v)) * x;
    a_rows.noalias() += w2 * x * rows[i];
  }
  const Eigen::LDLT<Eigen::Matrix2d> fit(normal);
  if (fit.info() != Eigen::Success || normal.determinant() <= 1e-12 * normal.trace() * normal.trace()) return 0.0;
  const Eigen::Vector2d theta = fit.solve(rhs);
  const Eigen::Matrix<double, 2, 6> a = fit.solve(a_rows);
  const Eigen::Matrix2d measurement = fit.solve(Eigen::Matrix2d::Identity()) * (0.5 * sum_w2);
  const Eigen::Matrix2d pose = a * others.solve(a.transpose());
  const Eigen::Matrix2d covariance = sigma * sigma * (measurement + pose);
  const Eigen::LDLT<Eigen::Matrix2d> c(covariance);
  if (c.info() != Eigen::Success) return 0.0;
  return theta.dot(c.solve(theta));
}

}  // namespace

FeatureInconsistency most_inconsistent_feature(const std::vector<EdgeObservation>& observations,
                                               const std::vector<int>& features, const std::vector<double>& positions,
                                               const PoseEstimate& estimate, const PoseEstimatorSettings& settings,
                                               const EdgeConsistencySettings& consistency) {
  FeatureInconsistency worst;
  if (!estimate.valid || observations.empty()) return worst;
  std::vector<double> e;
  std::vector<Row> rows;
  observation_rows(observations, estimate.cMo, e, rows);
  // The weights as the estimate used them (edge_weight × Tukey). The hybrid tracker's points are
  // left out: anchored on the previous frame's pose, they say how the object moved, not where it
  // is, and counted in they would vouch for a pose an edge has already bent (measured on the box
  // sequence: its occluder's border then turns the box by 13°, docs/tracker.md).
  std::vector<double> weights(estimate.weights.size());
  for (std::size_t i = 0; i < weights.size(); ++i) weights[i] = settings.edge_weight * estimate.weights[i];
  Matrix6 h = Matrix6::Zero();
  for (std::size_t i = 0; i < rows.size(); ++i) {
    h.noalias() += weights[i] * weights[i] * rows[i].transpose() * rows[i];
  }
  h.diagonal() += motion_prior_information(settings, estimate.sigma);
  std::vector<std::size_t> order(observations.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t l, std::size_t r) { return features[l] < features[r]; });
  std::vector<std::size_t> group;
  for (std::size_t k = 0; k < order.size();) {
    group.clear();
    const int feature = features[order[k]];
    for (; k < order.size() && features[order[k]] == feature; ++k) group.push_back(order[k]);
    if (observations[group.front()].kind == EdgeKind::circle) continue;
    if (static_cast<int>(group.size()) < consistency.min_sites) continue;
    const double chi2 = group_chi2(group, e, rows, weights, positions, h, estimate.sigma);
      if (chi2 > consistency.chi2_threshold && chi2 > worst.chi2) worst = {feature, chi2};
  }
  return worst;
}

}  // namespace vservo::tracker
