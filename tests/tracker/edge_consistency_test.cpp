// The edge-level outlier test on exact synthetic observations of a box: a whole edge moved as one
// (an occluder's border beside it) is found, consistent edges with image noise are not.
#include <random>

#include <catch2/catch.hpp>

#include "rendered_box.hpp"
#include "vservo/tracker/edge_consistency.hpp"
#include "vservo/tracker/model_edges.hpp"

using namespace vservo;
using namespace vservo::tracker;

namespace {

const Pose<double> kTruth = test::make_pose(0.02, -0.01, 0.5, 0.6, 0.5, 0.2);

struct Sites {
  std::vector<EdgeObservation> observations;
  std::vector<int> features;
  std::vector<double> positions;
};

// Points every 5% along the 12 edges of a box, projected exactly, with Gaussian image noise of
// `noise_px`; the sites of edge `shifted` are all moved `shift_px` along its image normal.
Sites box_sites(double noise_px, std::mt19937& rng, int shifted = -1, double shift_px = 0.0) {
  const ModelGeometry g = build_model_geometry(test::box_model(0.12, 0.10, 0.08));
  std::normal_distribution<double> noise(0.0, noise_px / 600.0);
  Sites s;
  for (std::size_t k = 0; k < g.edges.size(); ++k) {
    const ModelEdge& e = g.edges[k];
    const Eigen::Vector3d a = kTruth * e.first, b = kTruth * e.second;
    const Eigen::Vector2d direction = (b.head<2>() / b.z() - a.head<2>() / a.z()).normalized();
    const Eigen::Vector2d normal(-direction.y(), direction.x());
    const double shift = static_cast<int>(k) == shifted ? shift_px / 600.0 : 0.0;
    for (double t = 0.05; t < 1.0; t += 0.05) {
      const Eigen::Vector3d p = kTruth * (e.first + t * (e.second - e.first));
      const Eigen::Vector2d x = p.head<2>() / p.z() + shift * normal;
      s.observations.push_back({e.first, e.second, x.x() + noise(rng), x.y() + noise(rng)});
      s.features.push_back(static_cast<int>(k));
      s.positions.push_back(t);
    }
  }
  return s;
}

}  // namespace

TEST_CASE("edge_consistency_finds_an_edge_moved_as_a_whole") {
  for (int shifted : {0, 5, 11}) {
    std::mt19937 rng(static_cast<unsigned>(shifted + 1));
    // 1 px: within Tukey's window (c = 4.7 σ = 1.4 px at the scale's floor of 0.3 px), so the
    // sites keep weight and pull the pose, as an occluder's border did on the sequences.
    const Sites s = box_sites(0.1, rng, shifted, 1.0);
    PoseEstimatorSettings settings;
    settings.sigma_floor = 0.3 / 600.0;
    const PoseEstimate e = estimate_pose(s.observations, kTruth, settings);
    REQUIRE(e.valid);
    const FeatureInconsistency worst =
        most_inconsistent_feature(s.observations, s.features, s.positions, e, settings, EdgeConsistencySettings{});
    CHECK(worst.feature == shifted);
  }
}

TEST_CASE("edge_consistency_keeps_consistent_edges_with_noise") {
  // χ²₂ at p = 0.001 per edge, sites counted as two measurements (conservative for independent
  // noise): over 20 noisy views of 12 edges not one edge may be dropped.
  int dropped = 0;
  for (unsigned seed = 1; seed <= 20; ++seed) {
    std::mt19937 rng(seed);
    const Sites s = box_sites(0.3, rng);
    PoseEstimatorSettings settings;
    settings.sigma_floor = 0.3 / 600.0;
    const PoseEstimate e = estimate_pose(s.observations, kTruth, settings);
    REQUIRE(e.valid);
    if (most_inconsistent_feature(s.observations, s.features, s.positions, e, settings, EdgeConsistencySettings{})
            .feature >= 0) {
      ++dropped;
    }
  }
  CHECK(dropped == 0);
}
