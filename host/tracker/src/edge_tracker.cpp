#include "vservo/tracker/edge_tracker.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "vservo/tracker/moving_edges.hpp"
#include "vservo/tracker/visible_edges.hpp"

namespace vservo::tracker {
namespace {

using Clock = std::chrono::steady_clock;

double milliseconds_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

Eigen::Vector2d project(const CameraIntrinsics& camera, const Eigen::Vector3d& p) {
  return {camera.u0 + camera.px * p.x() / p.z(), camera.v0 + camera.py * p.y() / p.z()};
}

// Sites keep away from the ends of a visible segment, where the masks see the neighbouring edges.
constexpr double kEndMarginPx = 4.0;

}  // namespace

const char* to_string(TrackingStatus status) { return status == TrackingStatus::ok ? "ok" : "lost"; }

EdgeTracker::EdgeTracker(const CaoModel& model, const CameraIntrinsics& camera, const TrackerParameters& parameters)
    : geometry_(build_model_geometry(model)), camera_(camera), parameters_(parameters),
      masks_(parameters.mask_size, parameters.mask_count) {
  validate(parameters_);
  estimator_.sigma_floor = 0.5 / camera.px;  // half a pixel: the ME's sub-pixel noise is below it
  previous_by_edge_.resize(geometry_.edges.size());
}

void EdgeTracker::initialise(const Pose<double>& cMo) {
  cMo_ = cMo;
  last_good_ = cMo;
  face_visible_.assign(geometry_.faces.size(), false);
  for (auto& sites : previous_by_edge_) sites.clear();
  sites_.clear();
}

double EdgeTracker::previous_contrast(int edge, double t, double tolerance) const {
  const auto& previous = previous_by_edge_[static_cast<std::size_t>(edge)];
  const auto it = std::lower_bound(previous.begin(), previous.end(), t,
                                   [](const TrackedSite& s, double value) { return s.t < value; });
  double best = 0.0, best_distance = tolerance;
  if (it != previous.end() && std::abs(it->t - t) <= best_distance) {
    best = it->contrast;
    best_distance = std::abs(it->t - t);
  }
  if (it != previous.begin() && std::abs(std::prev(it)->t - t) <= best_distance) best = std::prev(it)->contrast;
  return best;
}

// Sites every sample_step pixels along the visible part of each visible edge, at the current
// pose, minus those the depth test hides behind another face.
void EdgeTracker::sample_sites(std::vector<Sample>& samples) const {
  samples.clear();
  const double margin = parameters_.mask_size / 2 + parameters_.range + 2;
  const auto segments = visible_segments(geometry_, face_visible_, cMo_, camera_, parameters_, margin);
  const auto faces = faces_in_camera(geometry_, cMo_);
  for (const VisibleSegment& segment : segments) {
    const ModelEdge& edge = geometry_.edges[static_cast<std::size_t>(segment.edge)];
    const Eigen::Vector3d a = cMo_ * edge.first;
    const Eigen::Vector3d b = cMo_ * edge.second;
    const Eigen::Vector3d pa = a + segment.t0 * (b - a), pb = a + segment.t1 * (b - a);
    const Eigen::Vector2d ia = project(camera_, pa), ib = project(camera_, pb);
    const double length = (ib - ia).norm();
    if (length < 2.0 * kEndMarginPx + 1.0) continue;
    const Eigen::Vector2d direction = (ib - ia) / length;
    const Eigen::Vector2d normal(-direction.y(), direction.x());
    const double tolerance_t = 0.5 * parameters_.sample_step / length * (segment.t1 - segment.t0);
    for (double s = kEndMarginPx; s <= length - kEndMarginPx; s += parameters_.sample_step) {
      // 3D point under the image point: 1/Z is affine along the image segment.
      const double f = s / length;
      const double u = f * pa.z() / ((1.0 - f) * pb.z() + f * pa.z());
      const Eigen::Vector3d point = pa + u * (pb - pa);
      if (point_is_hidden(faces, edge, point)) continue;
      const double t = segment.t0 + u * (segment.t1 - segment.t0);
      samples.push_back({segment.edge, t, previous_contrast(segment.edge, t, tolerance_t), ia + s * direction, normal});
    }
  }
}

FrameQuality EdgeTracker::grade(const PoseEstimate& estimate, int sampled) const {
  FrameQuality q;
  q.sites_sampled = sampled;
  q.sites = static_cast<int>(estimate.residuals.size());
  q.inliers = estimate.inliers;
  q.residual_px = estimate.residual_rms * camera_.px;
  q.iterations = estimate.iterations;
  const bool finite = estimate.cMo.matrix().allFinite() && estimate.cMo.translation().z() > parameters_.near_clip;
  const bool enough = q.sites >= failure_.min_sites && q.inliers >= failure_.min_inlier_ratio * q.sites;
  q.status = estimate.valid && finite && enough && q.residual_px <= failure_.max_residual_px ? TrackingStatus::ok
                                                                                               : TrackingStatus::lost;
  return q;
}

FrameQuality EdgeTracker::track(const cv::Mat& gray) {
  const auto start = Clock::now();
  update_face_visibility(geometry_, cMo_, parameters_, face_visible_);
  std::vector<Sample> samples;
  sample_sites(samples);
  std::vector<LineObservation> observations;
  std::vector<TrackedSite> found;
  observations.reserve(samples.size());
  for (const Sample& sample : samples) {
    const MovingEdgeMatch match =
        search_moving_edge(gray, masks_, parameters_, {sample.pixel, sample.normal, sample.previous_contrast});
    if (!match.found) continue;
    const ModelEdge& edge = geometry_.edges[static_cast<std::size_t>(sample.edge)];
    observations.push_back({edge.first, edge.second, camera_.normalised_x(match.pixel.x()),
                            camera_.normalised_y(match.pixel.y())});
    found.push_back({sample.edge, sample.t, match.pixel, match.contrast, 0.0});
  }
  const double me_ms = milliseconds_since(start);
  const auto pose_start = Clock::now();
  const PoseEstimate estimate = estimate_pose(observations, cMo_, estimator_);
  FrameQuality quality = grade(estimate, static_cast<int>(samples.size()));
  quality.moving_edges_ms = me_ms;
  quality.pose_ms = milliseconds_since(pose_start);
  for (auto& sites : previous_by_edge_) sites.clear();
  if (quality.status == TrackingStatus::ok) {
    cMo_ = estimate.cMo;
    last_good_ = cMo_;
    for (std::size_t i = 0; i < found.size(); ++i) {
      found[i].weight = estimate.weights[i];
      if (found[i].weight > 0.5) previous_by_edge_[static_cast<std::size_t>(found[i].edge)].push_back(found[i]);
    }
    for (auto& sites : previous_by_edge_) {
      std::sort(sites.begin(), sites.end(), [](const TrackedSite& l, const TrackedSite& r) { return l.t < r.t; });
    }
  } else {
    cMo_ = last_good_;  // re-initialise: next frame starts from the last good pose, fresh contrasts
  }
  sites_ = std::move(found);
  return quality;
}

}  // namespace vservo::tracker
