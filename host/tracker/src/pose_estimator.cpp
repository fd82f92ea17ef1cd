#include "vservo/tracker/pose_estimator.hpp"

#include <cmath>

#include <Eigen/Cholesky>

#include "vservo/tracker/circle_ellipse_feature.hpp"
#include "vservo/tracker/cylinder_limbs.hpp"
#include "vservo/tracker/point_line_feature.hpp"
#include "vservo/tracker/robust_weights.hpp"

namespace vservo::tracker {
namespace {

constexpr std::size_t kMinimumObservations = 6;

bool same_feature(const EdgeObservation& a, const EdgeObservation& b) {
  return a.kind == b.kind && a.limb_side == b.limb_side && a.radius == b.radius && a.a_o == b.a_o && a.b_o == b.b_o;
}

PointLineDistance feature_distance(const EdgeObservation& o, const ProjectedLine& line, const Pose<double>& cMo,
                                   double x, double y, bool& valid) {
  if (o.kind == EdgeKind::circle) {
    const EllipseDistance e = point_ellipse_distance({cMo * o.a_o, cMo.linear() * o.b_o, o.radius}, x, y);
    valid = e.valid;
    return {e.distance, e.row};
  }
  valid = line.valid;
  return point_line_distance(line, x, y);
}

// Distances and rows at cMo; a feature without an image (a line through the optical centre, a
// cylinder around it) gives zero (weight zero). Consecutive observations of one line or limb
// (sites are sampled feature by feature) share its projection. Of an observation's two points
// the nearer one is used.
void linearise(const std::vector<EdgeObservation>& observations, const Pose<double>& cMo,
               std::vector<double>& distances, std::vector<InteractionRow>* rows,
               std::vector<unsigned char>& used_second) {
  distances.resize(observations.size());
  used_second.assign(observations.size(), 0);
  if (rows != nullptr) rows->resize(observations.size());
  ProjectedLine line;
  for (std::size_t i = 0; i < observations.size(); ++i) {
    const EdgeObservation& o = observations[i];
    if (o.kind != EdgeKind::circle && (i == 0 || !same_feature(o, observations[i - 1]))) {
      line = o.kind == EdgeKind::line ? project_line(cMo * o.a_o, cMo * o.b_o)
                                      : cylinder_limb(cMo * o.a_o, cMo * o.b_o, o.radius, o.limb_side).line;
    }
    bool valid = false;
    PointLineDistance d = feature_distance(o, line, cMo, o.x, o.y, valid);
    if (o.has_second) {
      bool valid2 = false;
      const PointLineDistance d2 = feature_distance(o, line, cMo, o.x2, o.y2, valid2);
      if (valid2 && (!valid || std::abs(d2.distance) < std::abs(d.distance))) {
        d = d2;
        valid = true;
        used_second[i] = 1;
      }
    }
    distances[i] = valid ? d.distance : 0.0;
    if (rows != nullptr) (*rows)[i] = valid ? d.row : InteractionRow::Zero();
  }
}

// Prior ½ Σ_k (ξ_k / σ_k)² σ² on the twist ξ travelled from the initial pose, in the units of the
// data term ½ Σ w² e²: Hessian (σ/σ_k)² on the diagonal, gradient (σ/σ_k)² ξ_k.
void add_motion_prior(const PoseEstimatorSettings& settings, double sigma, const Twist<double>& travelled,
                      Eigen::Matrix<double, 6, 6>& h, Eigen::Matrix<double, 6, 1>& g) {
  const Eigen::Matrix<double, 6, 1> information = motion_prior_information(settings, sigma);
  h.diagonal() += information;
  g += information.cwiseProduct(travelled);
}


// A tracked point's two rows (zero when the point is behind the camera: weight zero).
using PointRows = Eigen::Matrix<double, 2, 6>;

void linearise_points(const std::vector<PointObservation>& points, const Pose<double>& cMo,
                      std::vector<double>& errors, std::vector<PointRows>* rows) {
  errors.resize(2 * points.size());
  if (rows != nullptr) rows->resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const PointReprojection r = point_reprojection(points[i], cMo);
    errors[2 * i] = r.valid ? r.error.x() : 0.0;
    errors[2 * i + 1] = r.valid ? r.error.y() : 0.0;
    if (rows != nullptr) (*rows)[i] = r.valid ? r.rows : PointRows::Zero();
  }
}

// Tukey weights per kind, each kind with its own MAD scale.
void weigh(const PoseEstimatorSettings& settings, std::vector<double>& scratch, PoseEstimate& estimate) {
  estimate.sigma = tukey_weights(estimate.residuals, settings.sigma_floor, estimate.weights, scratch);
  estimate.point_sigma = tukey_weights(estimate.point_residuals, settings.sigma_floor, estimate.point_weights, scratch);
}

// The prior is in the units of the data: the edges' scale, the points' when there are no edges.
double prior_scale(const PoseEstimate& estimate, bool edgeless) {
  return edgeless ? estimate.point_sigma : estimate.sigma;
}

void accumulate_edges(const std::vector<InteractionRow>& rows, const PoseEstimate& estimate, double kind_weight,
                      Eigen::Matrix<double, 6, 6>& h, Eigen::Matrix<double, 6, 1>& g) {
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const double w = kind_weight * estimate.weights[i];
    h.noalias() += w * w * rows[i].transpose() * rows[i];
    g.noalias() += w * w * estimate.residuals[i] * rows[i].transpose();
  }
}

void accumulate_points(const std::vector<PointRows>& rows, const PoseEstimate& estimate, double kind_weight,
                       Eigen::Matrix<double, 6, 6>& h, Eigen::Matrix<double, 6, 1>& g) {
  for (std::size_t i = 0; i < rows.size(); ++i) {
    for (int k = 0; k < 2; ++k) {
      const std::size_t j = 2 * i + static_cast<std::size_t>(k);
      const double w = kind_weight * estimate.point_weights[j];
      h.noalias() += w * w * rows[i].row(k).transpose() * rows[i].row(k);
      g.noalias() += w * w * estimate.point_residuals[j] * rows[i].row(k).transpose();
    }
  }
}

// Inliers, the weighted RMS residual over both kinds, and the points' information.
void summarise(const std::vector<PointRows>& point_rows, double point_weight, PoseEstimate& estimate) {
  double sum_w = 0.0;
  double sum_we2 = 0.0;
  estimate.inliers = 0;
  for (std::size_t i = 0; i < estimate.residuals.size(); ++i) {
    sum_w += estimate.weights[i];
    sum_we2 += estimate.weights[i] * estimate.residuals[i] * estimate.residuals[i];
    if (estimate.weights[i] > 0.5) ++estimate.inliers;
  }
  estimate.point_inliers = 0;
  for (std::size_t j = 0; j < estimate.point_residuals.size(); ++j) {
    sum_w += estimate.point_weights[j];
    sum_we2 += estimate.point_weights[j] * estimate.point_residuals[j] * estimate.point_residuals[j];
    if (j % 2 == 1 && estimate.point_weights[j] > 0.5 && estimate.point_weights[j - 1] > 0.5) ++estimate.point_inliers;
  }
  estimate.residual_rms = sum_w > 0.0 ? std::sqrt(sum_we2 / sum_w) : 0.0;
  Eigen::Matrix<double, 6, 1> unused = Eigen::Matrix<double, 6, 1>::Zero();
  estimate.point_information.setZero();
  accumulate_points(point_rows, estimate, point_weight, estimate.point_information, unused);
}

}  // namespace

Eigen::Matrix<double, 6, 1> motion_prior_information(const PoseEstimatorSettings& settings, double sigma) {
  Eigen::Matrix<double, 6, 1> information = Eigen::Matrix<double, 6, 1>::Zero();
  for (int k = 0; k < 6; ++k) {
    const double prior = k < 3 ? settings.prior_translation : settings.prior_rotation;
    if (prior > 0.0) information[k] = (sigma / prior) * (sigma / prior);
  }
  return information;
}

void observation_rows(const std::vector<EdgeObservation>& observations, const Pose<double>& cMo,
                      std::vector<double>& distances, std::vector<InteractionRow>& rows) {
  std::vector<unsigned char> used_second;
  linearise(observations, cMo, distances, &rows, used_second);
}

void observation_distances(const std::vector<EdgeObservation>& observations, const Pose<double>& cMo,
                           std::vector<double>& distances) {
  std::vector<unsigned char> used_second;
  linearise(observations, cMo, distances, nullptr, used_second);
}

PoseEstimate estimate_pose(const std::vector<EdgeObservation>& observations, const Pose<double>& initial,
                           const PoseEstimatorSettings& settings) {
  return estimate_pose(observations, {}, initial, settings);
}

PoseEstimate estimate_pose(const std::vector<EdgeObservation>& observations, const std::vector<PointObservation>& points,
                           const Pose<double>& initial, const PoseEstimatorSettings& settings) {
  PoseEstimate estimate;
  estimate.cMo = initial;
  if (observations.size() + 2 * points.size() < kMinimumObservations) return estimate;
  std::vector<InteractionRow> rows;
  std::vector<PointRows> point_rows;
  std::vector<double> scratch;
  Twist<double> travelled = Twist<double>::Zero();  // Σ v: first-order twist from `initial`
  for (int iteration = 0; iteration < settings.max_iterations; ++iteration) {
    linearise(observations, estimate.cMo, estimate.residuals, &rows, estimate.used_second);
    linearise_points(points, estimate.cMo, estimate.point_residuals, &point_rows);
    weigh(settings, scratch, estimate);
    Eigen::Matrix<double, 6, 6> h = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::Matrix<double, 6, 1> g = Eigen::Matrix<double, 6, 1>::Zero();
    accumulate_edges(rows, estimate, settings.edge_weight, h, g);
    accumulate_points(point_rows, estimate, settings.point_weight, h, g);
    add_motion_prior(settings, prior_scale(estimate, observations.empty()), travelled, h, g);
    const Eigen::LDLT<Eigen::Matrix<double, 6, 6>> solver(h);
    if (solver.info() != Eigen::Success || h.diagonal().minCoeff() <= 0.0) return estimate;
    const Twist<double> v = -settings.gain * solver.solve(g);
    if (!v.allFinite()) return estimate;
    estimate.cMo = twist_exp(v).inverse() * estimate.cMo;
    travelled += v;
    estimate.iterations = iteration + 1;
    if (v.norm() < settings.step_tolerance) {
      estimate.converged = true;
      break;
    }
  }
  linearise(observations, estimate.cMo, estimate.residuals, nullptr, estimate.used_second);
  linearise_points(points, estimate.cMo, estimate.point_residuals, &point_rows);
  weigh(settings, scratch, estimate);
  summarise(point_rows, settings.point_weight, estimate);
  estimate.valid = true;
  return estimate;
}

}  // namespace vservo::tracker
