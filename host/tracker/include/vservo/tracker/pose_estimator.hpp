// Pose by robust virtual visual servoing (Comport, Marchand, Pressigout, Chaumette 2006, §3):
// the camera of the pose cMo is moved virtually until the projected model lines pass through the
// measured edge points. Each iteration computes the distances e and rows L of every observation
// at the current pose, Tukey weights W from e (robust_weights), the Gauss–Newton step
//   v = −λ (W L)⁺ W e = −λ (Lᵀ W² L)⁻¹ Lᵀ W² e
// (normal equations: 6×6, no heap), and moves the camera by the exponential map,
// cMo ← exp(v)⁻¹ · cMo. It stops when the step is below `step_tolerance` or after
// `max_iterations`.
//
// With tracked model points (the hybrid tracker) their reprojection errors (point_reprojection)
// enter the same normal equations, two rows a point. Each kind of feature has its own Tukey scale
// (residuals of one kind centred and scaled by their own MAD: a pixel of edge distance and a pixel
// of point reprojection do not have the same spread) and its own weight, which multiplies its rows
// and errors: H = Σ_E (k_E w)² LᵀL + Σ_P (k_P w)² LᵀL.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "vservo/common/se3.hpp"
#include "vservo/tracker/point_reprojection.hpp"

namespace vservo::tracker {

// A measured edge point (normalised coordinates) that must lie on the image of a model feature
// (object frame): for `line`, the line through a_o and b_o (point_line_feature); for `limb`, limb
// `limb_side` (0 or 1) of the cylinder of axis a_o → b_o and `radius` (cylinder_limbs); for
// `circle`, the ellipse of the circle of centre a_o, unit normal b_o and `radius`
// (circle_ellipse_feature).
enum class EdgeKind { line, limb, circle };

struct EdgeObservation {
  Eigen::Vector3d a_o = Eigen::Vector3d::Zero();
  Eigen::Vector3d b_o = Eigen::Vector3d::UnitX();
  double x = 0.0;
  double y = 0.0;
  EdgeKind kind = EdgeKind::line;
  int limb_side = 0;
  double radius = 0.0;
  // A second candidate point: each iteration uses whichever of the two is nearer the feature's
  // image at the current pose (nearest-neighbour association).
  bool has_second = false;
  double x2 = 0.0;
  double y2 = 0.0;
};

struct PoseEstimatorSettings {
  int max_iterations = 30;
  double gain = 1.0;              // λ
  double step_tolerance = 1e-9;   // |v| (metres + radians) below which the loop stops
  double sigma_floor = 1.0 / 600.0;  // floor of the robust scale, normalised units (~1 pixel)
  // Motion prior (0 disables; the defaults are weak): the pose is expected within about this much of `initial` — a
  // Gaussian prior on the twist from the initial pose, of standard deviations prior_translation
  // (metres) and prior_rotation (radians), against measurements of standard deviation `sigma`.
  // It adds (σ/σ_prior)² to the diagonal of LᵀW²L, which decides only the directions the edges do
  // not see (a face seen through a gap: three lines of a plane) and leaves the others to the data.
  double prior_translation = 0.05;               // 5 cm
  double prior_rotation = 15.0 * 3.14159265358979323846 / 180.0;  // 15°
  // Weights of the two kinds of feature (k_E, k_P above): they multiply each row and error of
  // their kind, against the other kind and the motion prior.
  double edge_weight = 1.0;
  double point_weight = 1.0;
};

struct PoseEstimate {
  Pose<double> cMo = Pose<double>::Identity();
  int iterations = 0;
  bool converged = false;
  bool valid = false;   // false: too few observations or a singular system
  double sigma = 0.0;   // last robust scale, normalised units
  double residual_rms = 0.0;  // weighted RMS distance at the final pose, normalised units
  int inliers = 0;            // observations with weight > 0.5
  std::vector<double> weights;
  std::vector<double> residuals;
  std::vector<unsigned char> used_second;  // per observation: 1 when its second point was used
  // Of the tracked points: Tukey weights and errors, two per point (x then y), their scale, the
  // points with both weights > 0.5, and their information Σ (k_P w)² LᵀL at the final pose.
  std::vector<double> point_weights;
  std::vector<double> point_residuals;
  double point_sigma = 0.0;
  int point_inliers = 0;
  Eigen::Matrix<double, 6, 6> point_information = Eigen::Matrix<double, 6, 6>::Zero();
};

PoseEstimate estimate_pose(const std::vector<EdgeObservation>& observations, const Pose<double>& initial,
                           const PoseEstimatorSettings& settings);
// Edges and tracked points together (either may be empty).
PoseEstimate estimate_pose(const std::vector<EdgeObservation>& observations, const std::vector<PointObservation>& points,
                           const Pose<double>& initial, const PoseEstimatorSettings& settings);

// Distances (the error vector e) of the observations at a pose, for tests and diagnostics.
void observation_distances(const std::vector<EdgeObservation>& observations, const Pose<double>& cMo,
                           std::vector<double>& distances);
// Distances and their rows (∂e/∂v) at a pose, each from the nearer of an observation's two points.
void observation_rows(const std::vector<EdgeObservation>& observations, const Pose<double>& cMo,
                      std::vector<double>& distances, std::vector<Eigen::Matrix<double, 1, 6>>& rows);
// The motion prior's information (σ/σ_k)² per twist component at measurement scale σ (0 where
// the prior is disabled): what estimate_pose adds to the diagonal of LᵀW²L.
Eigen::Matrix<double, 6, 1> motion_prior_information(const PoseEstimatorSettings& settings, double sigma);

}  // namespace vservo::tracker
