// The hybrid tracker against edge-only on the sequence made for it: the box of sim/scene turning
// three times as fast as in the accuracy sequences (up to about 10 px a frame), blurred over half
// a frame interval, every face richly textured and of nearly one grey level (its edges barely
// steps), no occluder and no lighting change. Both trackers start from the true first pose.
//
// Measured on seeds 1–6 (docs/tracker.md; seed 1 was the one the tracker was developed on, seeds 3
// and 4 are tested here): edge-only median 12–66 mm and 4.1–41°, 37–69 of 90 frames lost; hybrid
// median 0.19–1.10 mm and 0.15–0.73°, 0–15 frames lost. The bounds: hybrid median within 2 mm and
// 1° and at least 5 times smaller than edge-only's (measured ratios 8.8–200), hybrid frames lost
// at most half of edge-only's (measured at least 2.4 times fewer) and at most 20. The worst frames
// are not compared: on seeds 5 and 6 the hybrid loses the box for 15 frames too (44–50 mm).
#include <algorithm>
#include <cmath>
#include <vector>

#include <catch2/catch.hpp>

#include "scene_sequence.hpp"
#include "vservo/tracker/edge_tracker.hpp"

using namespace vservo;
using namespace vservo::tracker;

namespace {

struct Outcome {
  double median_mm = 0.0;
  double median_deg = 0.0;
  int lost = 0;
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

Outcome track(const sim::scene::SequenceGenerator& generator, const std::vector<cv::Mat1b>& frames,
              FeatureSet features) {
  TrackerParameters parameters;
  parameters.sample_step = 4;
  parameters.range = 7;
  parameters.features = features;
  EdgeTracker tracker(test::scene_model(generator), test::scene_camera(generator), parameters);
  tracker.initialise(generator.pose(0));
  std::vector<double> t;
  std::vector<double> r;
  Outcome outcome;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    if (tracker.track(frames[k]).status != TrackingStatus::ok) ++outcome.lost;
    const Pose<double> truth = generator.pose(static_cast<int>(k));
    t.push_back((tracker.pose().translation() - truth.translation()).norm());
    r.push_back(theta_u(Eigen::Matrix3d(tracker.pose().linear().transpose() * truth.linear())).norm());
  }
  outcome.median_mm = 1e3 * median(t);
  outcome.median_deg = median(r) * 180.0 / 3.14159265358979323846;
  return outcome;
}

sim::scene::SequenceOptions fast_textured_box(std::uint64_t seed) {
  sim::scene::SequenceOptions options;
  options.frames = 90;
  options.seed = seed;
  options.speed = 3.0;
  options.blur_samples = 5;
  options.rich_texture = true;
  options.occlusion = false;
  options.lighting = false;
  return options;
}

}  // namespace

TEST_CASE("hybrid_tracker_holds_a_fast_blurred_textured_box_that_edge_only_loses") {
  for (const std::uint64_t seed : {3U, 4U}) {
    const sim::scene::SequenceGenerator generator(fast_textured_box(seed));
    std::vector<cv::Mat1b> frames;
    for (int k = 0; k < generator.options().frames; ++k) frames.push_back(generator.render(k).image);
    const Outcome edge = track(generator, frames, FeatureSet::edge);
    const Outcome hybrid = track(generator, frames, FeatureSet::hybrid);
    INFO("seed " << seed << ": edge-only median " << edge.median_mm << " mm " << edge.median_deg << " deg, lost "
                 << edge.lost << "; hybrid median " << hybrid.median_mm << " mm " << hybrid.median_deg << " deg, lost "
                 << hybrid.lost);
    CHECK(hybrid.median_mm < 2.0);
    CHECK(hybrid.median_deg < 1.0);
    CHECK(5.0 * hybrid.median_mm < edge.median_mm);
    CHECK(5.0 * hybrid.median_deg < edge.median_deg);
    CHECK(hybrid.lost <= 20);
    CHECK(2 * hybrid.lost <= edge.lost);
  }
}
