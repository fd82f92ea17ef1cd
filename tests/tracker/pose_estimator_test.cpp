// Robust VVS on exact synthetic observations: convergence from a perturbed pose, and the same pose
// when 30% of the measurements are outliers.
#include <random>

#include <catch2/catch.hpp>

#include "rendered_box.hpp"
#include "vservo/tracker/model_edges.hpp"
#include "vservo/tracker/pose_estimator.hpp"

using namespace vservo;
using namespace vservo::tracker;

namespace {

constexpr double kPi = 3.14159265358979323846;

// Points every 2 cm along the 9 visible edges of a box seen from a corner, projected exactly, with
// Gaussian image noise of `noise_px`.
std::vector<EdgeObservation> box_observations(const Pose<double>& cMo, double noise_px, std::mt19937& rng) {
  const ModelGeometry g = build_model_geometry(test::box_model(0.12, 0.10, 0.08));
  std::normal_distribution<double> noise(0.0, noise_px / 600.0);
  std::vector<EdgeObservation> observations;
  for (const ModelEdge& e : g.edges) {
    for (double t = 0.05; t < 1.0; t += 0.05) {
      const Eigen::Vector3d p = cMo * (e.first + t * (e.second - e.first));
      observations.push_back({e.first, e.second, p.x() / p.z() + noise(rng), p.y() / p.z() + noise(rng)});
    }
  }
  return observations;
}

const Pose<double> kTruth = test::make_pose(0.02, -0.01, 0.5, 0.6, 0.5, 0.2);

}  // namespace

TEST_CASE("vvs_converges_to_the_true_pose_from_a_perturbed_one") {
  std::mt19937 rng(1);
  const auto observations = box_observations(kTruth, 0.0, rng);
  const Pose<double> start = test::make_pose(0.01, 0.01, 0.02, 0.03, -0.02, 0.02) * kTruth;
  PoseEstimatorSettings settings;
  settings.prior_translation = settings.prior_rotation = 0.0;  // plain Gauss–Newton: exact optimum
  const PoseEstimate e = estimate_pose(observations, start, settings);
  REQUIRE(e.valid);
  REQUIRE(e.converged);
  // Exact data: Gauss–Newton converges quadratically to the exact pose up to round-off.
  REQUIRE(test::translation_error(e.cMo, kTruth) < 1e-9);
  REQUIRE(test::rotation_error(e.cMo, kTruth) < 1e-9);
  REQUIRE(e.inliers == static_cast<int>(observations.size()));
}

TEST_CASE("vvs_pose_is_unchanged_by_30_percent_outliers") {
  std::mt19937 rng(2);
  auto observations = box_observations(kTruth, 0.2, rng);
  const PoseEstimate clean = estimate_pose(observations, kTruth, PoseEstimatorSettings{});
  // Move every third-and-a-bit site (30%) 3 to 7 pixels off its edge, as a wrong Moving Edge would.
  std::uniform_real_distribution<double> offset(3.0 / 600.0, 7.0 / 600.0);
  std::bernoulli_distribution side(0.5);
  std::size_t moved = 0;
  for (std::size_t i = 0; i < observations.size(); i += 1) {
    if (i % 10 >= 3) continue;
    observations[i].x += side(rng) ? offset(rng) : -offset(rng);
    observations[i].y += side(rng) ? offset(rng) : -offset(rng);
    ++moved;
  }
  REQUIRE(moved * 10 >= observations.size() * 3);
  const Pose<double> start = test::make_pose(0.003, -0.002, 0.005, 0.01, 0.0, -0.01) * kTruth;
  PoseEstimatorSettings settings;
  settings.sigma_floor = 0.5 / 600.0;
  const PoseEstimate robust = estimate_pose(observations, start, settings);
  REQUIRE(robust.valid);
  // The bounds on the sequences (2 mm, 0.5°) hold here against the truth and the clean fit.
  REQUIRE(test::translation_error(robust.cMo, kTruth) < 0.002);
  REQUIRE(test::rotation_error(robust.cMo, kTruth) < 0.5 * kPi / 180);
  REQUIRE(test::translation_error(robust.cMo, clean.cMo) < 0.002);
  // Least squares without weights would be pulled off: the robust fit must do far better than it.
  settings.sigma_floor = 1.0;  // c = 4.7 rad: every weight ≈ 1, plain least squares
  const PoseEstimate plain = estimate_pose(observations, start, settings);
  REQUIRE(test::translation_error(plain.cMo, kTruth) > 2.0 * test::translation_error(robust.cMo, kTruth));
}

TEST_CASE("vvs_refuses_too_few_observations") {
  std::mt19937 rng(3);
  auto observations = box_observations(kTruth, 0.0, rng);
  observations.resize(5);
  REQUIRE_FALSE(estimate_pose(observations, kTruth, PoseEstimatorSettings{}).valid);
}

TEST_CASE("motion_prior_makes_an_underdetermined_fit_well_posed") {
  std::mt19937 rng(4);
  const auto all = box_observations(kTruth, 0.0, rng);
  // Only the points of two edges: four constraints for six unknowns.
  const ModelGeometry g = build_model_geometry(test::box_model(0.12, 0.10, 0.08));
  std::vector<EdgeObservation> two_edges;
  for (const EdgeObservation& o : all) {
    if (o.a_o == g.edges[0].first && o.b_o == g.edges[0].second) two_edges.push_back(o);
    if (o.a_o == g.edges[1].first && o.b_o == g.edges[1].second) two_edges.push_back(o);
  }
  REQUIRE(two_edges.size() >= 20);
  const Pose<double> start = test::make_pose(0.002, -0.001, 0.003, 0.01, 0.0, -0.01) * kTruth;
  const PoseEstimate with = estimate_pose(two_edges, start, PoseEstimatorSettings{});
  REQUIRE(with.valid);
  // The two lines are fitted: the prior, 1e-3 of the data weight, leaves distances of 2e-6
  // (0.001 px) measured, bounded by 1e-5 (0.006 px)...
  for (double r : with.residuals) REQUIRE(std::abs(r) < 1e-5);
  // ... and the unseen directions stay where they started: the pose moves no further from the
  // start than the truth is (a minimum-norm step, not a drift along the null space).
  const double start_to_truth = test::translation_error(start, kTruth);
  REQUIRE(test::translation_error(with.cMo, start) <= start_to_truth);
}

TEST_CASE("motion_prior_does_not_bias_a_well_seen_pose") {
  std::mt19937 rng(6);
  const auto observations = box_observations(kTruth, 0.0, rng);
  const Pose<double> start = test::make_pose(0.005, 0.005, 0.01, 0.02, -0.01, 0.01) * kTruth;
  const PoseEstimate e = estimate_pose(observations, start, PoseEstimatorSettings{});
  REQUIRE(e.valid);
  // The default prior (5 cm, 15°) weighs (σ/σ_prior)² ≈ 1e-3 against Σ w² LᵀL ≈ 1e2–1e3 per
  // axis: its pull on a start 1 cm and 1° away is a few micrometres (1.3 µm measured) and 1e-5 rad.
  REQUIRE(test::translation_error(e.cMo, kTruth) < 1e-5);
  REQUIRE(test::rotation_error(e.cMo, kTruth) < 1e-4);
}

namespace {

// Points on the box's surface (a 1 cm grid on its faces, in front of the camera), projected
// exactly, with Gaussian noise of `noise_px`.
std::vector<PointObservation> box_points(const Pose<double>& cMo, double noise_px, std::mt19937& rng) {
  std::normal_distribution<double> noise(0.0, noise_px / 600.0);
  std::vector<PointObservation> points;
  for (double x = -0.05; x <= 0.05; x += 0.01) {
    for (double y = -0.04; y <= 0.04; y += 0.01) {
      for (double z : {-0.04, 0.04}) {
        const Eigen::Vector3d o(x, y, z);
        const Eigen::Vector3d p = cMo * o;
        points.push_back({o, p.x() / p.z() + noise(rng), p.y() / p.z() + noise(rng)});
      }
    }
  }
  return points;
}

}  // namespace

TEST_CASE("vvs_from_edges_and_points_converges_to_the_true_pose") {
  std::mt19937 rng(3);
  const auto edges = box_observations(kTruth, 0.0, rng);
  const auto points = box_points(kTruth, 0.0, rng);
  const Pose<double> start = test::make_pose(0.01, 0.01, 0.02, 0.03, -0.02, 0.02) * kTruth;
  PoseEstimatorSettings settings;
  settings.prior_translation = settings.prior_rotation = 0.0;
  for (const auto* edge_set : {&edges, static_cast<const std::vector<EdgeObservation>*>(nullptr)}) {
    const PoseEstimate e = estimate_pose(edge_set != nullptr ? *edge_set : std::vector<EdgeObservation>{}, points,
                                         start, settings);
    REQUIRE(e.valid);
    REQUIRE(test::translation_error(e.cMo, kTruth) < 1e-9);
    REQUIRE(test::rotation_error(e.cMo, kTruth) < 1e-9);
    REQUIRE(e.point_inliers == static_cast<int>(points.size()));
  }
}

// Edges measured to 0.2 px and points to 1.5 px: under one shared scale (the edges' 0.3 px floor)
// Tukey would reject most points; each kind's own MAD keeps them.
TEST_CASE("vvs_weighs_each_feature_kind_with_its_own_robust_scale") {
  std::mt19937 rng(4);
  const auto edges = box_observations(kTruth, 0.2, rng);
  const auto points = box_points(kTruth, 1.5, rng);
  PoseEstimatorSettings settings;
  settings.sigma_floor = 0.3 / 600.0;
  const PoseEstimate e = estimate_pose(edges, points, kTruth, settings);
  REQUIRE(e.valid);
  REQUIRE(e.sigma * 600.0 < 0.35);
  REQUIRE(e.point_sigma * 600.0 == Approx(1.5).epsilon(0.25));
  REQUIRE(e.point_inliers >= static_cast<int>(0.9 * static_cast<double>(points.size())));
  REQUIRE(e.inliers >= static_cast<int>(0.9 * static_cast<double>(edges.size())));
}

TEST_CASE("vvs_rejects_points_that_moved_off_their_model_point") {
  std::mt19937 rng(5);
  const auto edges = box_observations(kTruth, 0.2, rng);
  auto points = box_points(kTruth, 0.2, rng);
  for (std::size_t i = 0; i < points.size(); i += 5) points[i].x += 10.0 / 600.0;  // 20 %, 10 px
  const Pose<double> start = test::make_pose(0.003, -0.002, 0.005, 0.01, 0.0, -0.01) * kTruth;
  const PoseEstimate e = estimate_pose(edges, points, start, PoseEstimatorSettings{});
  REQUIRE(e.valid);
  for (std::size_t i = 0; i < points.size(); i += 5) REQUIRE(e.point_weights[2 * i] == 0.0);
  REQUIRE(test::translation_error(e.cMo, kTruth) < 0.001);
  REQUIRE(test::rotation_error(e.cMo, kTruth) < 0.2 * kPi / 180);
}
