#include "vservo/tracker/edge_tracker.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "vservo/tracker/ambiguous_site.hpp"
#include "vservo/tracker/circle_ellipse_feature.hpp"
#include "vservo/tracker/cylinder_limbs.hpp"
#include "vservo/tracker/edge_consistency.hpp"
#include "vservo/tracker/face_image_width.hpp"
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
constexpr double kPi = 3.14159265358979323846;
// Frames a contrast is remembered without an inlier match (a third of a second at 30 Hz).
constexpr int kContrastMemoryFrames = 10;
// Features the edge-level test may drop in one frame (a box shows 7–9 edges).
constexpr int kMaxDroppedFeatures = 3;
// Tracked points needed to predict the pose from them alone: far above the 3 a pose needs, so that
// their own Tukey scale is measured on enough of them (the faces take 12 or more each).
constexpr std::size_t kMinPredictingPoints = 20;

const TrackerParameters& validated(const TrackerParameters& parameters) {
  validate(parameters);  // before the masks are built from them
  return parameters;
}

}  // namespace

const char* to_string(TrackingStatus status) { return status == TrackingStatus::ok ? "ok" : "lost"; }

EdgeTracker::EdgeTracker(const CaoModel& model, const CameraIntrinsics& camera, const TrackerParameters& parameters)
    : geometry_(build_model_geometry(model)), cylinders_(model.cylinders), points_(model.points), camera_(camera),
      parameters_(validated(parameters)), masks_(parameters.mask_size, parameters.mask_count),
      face_points_(geometry_, camera, parameters) {
  // 0.3 pixel: above the ME's sub-pixel error on clean edges (worst 0.12 px); on the sequences
  // 0.25–0.3 px is best, 0.2 px loses the box, 0.35 px lets the nonconvex block drift (docs/tracker.md).
  estimator_.sigma_floor = 0.3 / camera.px;
  estimator_.edge_weight = parameters_.edge_weight;
  estimator_.point_weight = parameters_.point_weight;
  for (const CaoCircle& c : model.circles) add_circle(c);
  memory_by_edge_.resize(geometry_.edges.size() + 2 * cylinders_.size() + circles_.size());
}

// A circle's plane comes from its three points; it is a cylinder's cap when it is centred on an
// end of the axis with the cylinder's radius.
void EdgeTracker::add_circle(const CaoCircle& c) {
  const Eigen::Vector3d centre = points_[static_cast<std::size_t>(c.centre)];
  const Eigen::Vector3d normal = (points_[static_cast<std::size_t>(c.on_plane_first)] - centre)
                                     .cross(points_[static_cast<std::size_t>(c.on_plane_second)] - centre);
  if (normal.norm() < 1e-12 || !(c.radius > 0.0)) return;  // no plane: nothing to track
  ModelCircle circle{centre, normal.normalized(), c.radius, false, Eigen::Vector3d::Zero()};
  for (const CaoCylinder& cylinder : cylinders_) {
    const Eigen::Vector3d a = points_[static_cast<std::size_t>(cylinder.axis_first)];
    const Eigen::Vector3d b = points_[static_cast<std::size_t>(cylinder.axis_second)];
    if (std::abs(cylinder.radius - c.radius) > 1e-9 * c.radius) continue;
    if ((centre - a).norm() < 1e-12) circle = {centre, circle.normal, c.radius, true, (a - b).normalized()};
    if ((centre - b).norm() < 1e-12) circle = {centre, circle.normal, c.radius, true, (b - a).normalized()};
  }
  circles_.push_back(circle);
}

void EdgeTracker::initialise(const Pose<double>& cMo) {
  cMo_ = cMo;
  last_good_ = cMo;
  face_visible_.assign(geometry_.faces.size(), false);
  for (auto& memory : memory_by_edge_) memory.clear();
  sites_.clear();
  face_points_.clear();
  previous_.release();
}

void EdgeTracker::set_features(FeatureSet features) {
  parameters_.features = features;
  if (!hybrid()) face_points_.clear();
}

EdgeTracker::ContrastMemory EdgeTracker::remembered_contrast(int edge, double t, double tolerance) const {
  const auto& memory = memory_by_edge_[static_cast<std::size_t>(edge)];
  const auto it = std::lower_bound(memory.begin(), memory.end(), t,
                                   [](const ContrastMemory& m, double value) { return m.t < value; });
  ContrastMemory best{t, 0.0, 0};
  double best_distance = tolerance;
  if (it != memory.end() && std::abs(it->t - t) <= best_distance) {
    best = *it;
    best_distance = std::abs(it->t - t);
  }
  if (it != memory.begin() && std::abs(std::prev(it)->t - t) <= best_distance) best = *std::prev(it);
  return best;
}

// Inlier matches renew their point's contrast; the other sampled points keep theirs a while.
void EdgeTracker::remember_contrasts(const std::vector<Sample>& samples, const std::vector<int>& match_of_sample,
                                     const PoseEstimate& estimate, bool ok) {
  for (auto& memory : memory_by_edge_) memory.clear();
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const Sample& sample = samples[i];
    auto& memory = memory_by_edge_[static_cast<std::size_t>(sample.edge)];
    const int match = match_of_sample[i];
    if (ok && match >= 0 && estimate.weights[static_cast<std::size_t>(match)] > 0.5) {
      memory.push_back({sample.t, sites_[static_cast<std::size_t>(match)].contrast, 0});  // sites_ of this frame
    } else if (sample.memory.contrast != 0.0 && sample.memory.age < kContrastMemoryFrames) {
      memory.push_back({sample.t, sample.memory.contrast, sample.memory.age + 1});
    }
  }
  for (auto& memory : memory_by_edge_) {
    std::sort(memory.begin(), memory.end(), [](const ContrastMemory& l, const ContrastMemory& r) { return l.t < r.t; });
  }
}

bool EdgeTracker::visible_limb(std::size_t c, int side, double margin, Eigen::Vector3d& a_c,
                               Eigen::Vector3d& b_c) const {
  const CaoCylinder& cylinder = cylinders_[c];
  const CylinderLimb limb = cylinder_limb(cMo_ * points_[static_cast<std::size_t>(cylinder.axis_first)],
                                          cMo_ * points_[static_cast<std::size_t>(cylinder.axis_second)],
                                          cylinder.radius, side);
  if (!limb.line.valid) return false;
  double t0 = 0.0;
  double t1 = 1.0;
  if (!clip_segment(limb.first_c, limb.second_c, camera_, parameters_, margin, t0, t1)) return false;
  a_c = limb.first_c + t0 * (limb.second_c - limb.first_c);
  b_c = limb.first_c + t1 * (limb.second_c - limb.first_c);
  return true;
}

// Sites every sample_step pixels along the image of a_c + t (b_c − a_c), t in [t0, t1] (camera
// frame), minus those the depth test hides behind a face other than `owner`'s.
void EdgeTracker::sample_segment(int feature, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double t0,
                                 double t1, const ModelEdge& owner, const std::vector<CameraFace>& faces,
                                 const std::vector<Eigen::Vector2d>& hidden_points, std::vector<Sample>& samples) const {
  const Eigen::Vector3d pa = a + t0 * (b - a);
  const Eigen::Vector3d pb = a + t1 * (b - a);
  const Eigen::Vector2d ia = project(camera_, pa);
  const Eigen::Vector2d ib = project(camera_, pb);
  const double length = (ib - ia).norm();
  if (length < 2.0 * kEndMarginPx + 1.0) return;
  const Eigen::Vector2d direction = (ib - ia) / length;
  const Eigen::Vector2d normal(-direction.y(), direction.x());
  const double tolerance_t = 0.5 * parameters_.sample_step / length * (t1 - t0);
  // Sites at kEndMarginPx + k·step, counted in integers (CERT FLP30-C: no float loop counter).
  for (int k = 0;; ++k) {
    const double s = kEndMarginPx + k * parameters_.sample_step;
    if (s > length - kEndMarginPx) break;
    // 3D point under the image point: 1/Z is affine along the image segment.
    const double f = s / length;
    const double u = f * pa.z() / ((1.0 - f) * pb.z() + f * pa.z());
    if (point_is_hidden(faces, owner, pa + u * (pb - pa))) continue;
    const Eigen::Vector2d pixel = ia + s * direction;
    if (site_is_ambiguous(pixel, direction, normal, hidden_points, ambiguity_distance_px(parameters_.mask_size))) {
      continue;
    }
    const double t = t0 + u * (t1 - t0);
    samples.push_back({feature, t, remembered_contrast(feature, t, tolerance_t), pixel, normal});
  }
}

std::vector<Eigen::Vector3d> EdgeTracker::visible_rim(std::size_t k, double margin, double step_px,
                                                      const std::vector<CameraFace>& faces) const {
  std::vector<Eigen::Vector3d> rim;
  const ModelCircle& circle = circles_[k];
  const Eigen::Vector3d camera_o = cMo_.inverse().translation();
  if (circle.is_cap && (camera_o - circle.centre).dot(circle.outward) <= 0.0) return rim;
  const Eigen::Vector3d centre_c = cMo_ * circle.centre;
  if (centre_c.z() <= parameters_.near_clip) return rim;
  const Eigen::Vector3d e1 = circle.normal.unitOrthogonal();
  const Eigen::Vector3d e2 = circle.normal.cross(e1);
  const double perimeter_px = 2.0 * kPi * circle.radius * camera_.px / centre_c.z();
  const int count = std::max(8, static_cast<int>(perimeter_px / step_px));
  static const ModelEdge kNoFaces;
  for (int j = 0; j < count; ++j) {
    const double phi = 2.0 * kPi * j / count;
    const Eigen::Vector3d p = cMo_ * (circle.centre + circle.radius * (std::cos(phi) * e1 + std::sin(phi) * e2));
    if (p.z() < parameters_.near_clip || p.z() > parameters_.far_clip) continue;
    const Eigen::Vector2d pixel = project(camera_, p);
    if (pixel.x() < margin || pixel.y() < margin || pixel.x() > camera_.width - 1 - margin ||
        pixel.y() > camera_.height - 1 - margin || point_is_hidden(faces, kNoFaces, p)) {
      continue;
    }
    rim.push_back(p);
  }
  return rim;
}

// Sites every sample_step pixels around a circle's visible rim; the normal is the ellipse's
// gradient, t the angle on the rim over 2π.
void EdgeTracker::sample_circle(std::size_t k, double margin, const std::vector<CameraFace>& faces,
                                std::vector<Sample>& samples) const {
  const ModelCircle& circle = circles_[k];
  const CircleInCamera in_camera{cMo_ * circle.centre, cMo_.linear() * circle.normal, circle.radius};
  const int feature = static_cast<int>(geometry_.edges.size() + 2 * cylinders_.size() + k);
  const Eigen::Vector3d e1_c = cMo_.linear() * circle.normal.unitOrthogonal();
  const Eigen::Vector3d e2_c = in_camera.normal.cross(e1_c);
  const std::vector<Eigen::Vector3d> rim = visible_rim(k, margin, parameters_.sample_step, faces);
  const double tolerance_t = rim.empty() ? 0.0 : 0.5 / static_cast<double>(rim.size());
  for (const Eigen::Vector3d& p : rim) {
    const double x = p.x() / p.z();
    const double y = p.y() / p.z();
    const EllipseDistance d = point_ellipse_distance(in_camera, x, y);
    if (!d.valid) continue;
    const Eigen::Vector2d normal = Eigen::Vector2d(d.gradient.x() / camera_.px, d.gradient.y() / camera_.py).normalized();
    const Eigen::Vector3d radial = p - in_camera.centre;
    double t = std::atan2(radial.dot(e2_c), radial.dot(e1_c)) / (2.0 * kPi);
    if (t < 0.0) t += 1.0;
    samples.push_back({feature, t, remembered_contrast(feature, t, tolerance_t), project(camera_, p), normal});
  }
}

// Image points, one a pixel, of the parts of candidate edges that the object itself hides.
std::vector<Eigen::Vector2d> EdgeTracker::hidden_edge_points(const std::vector<VisibleSegment>& segments,
                                                             const std::vector<CameraFace>& faces) const {
  std::vector<Eigen::Vector2d> points;
  for (const VisibleSegment& segment : segments) {
    const ModelEdge& edge = geometry_.edges[static_cast<std::size_t>(segment.edge)];
    const Eigen::Vector3d a = cMo_ * edge.first;
    const Eigen::Vector3d b = cMo_ * edge.second;
    const Eigen::Vector3d pa = a + segment.t0 * (b - a);
    const Eigen::Vector3d pb = a + segment.t1 * (b - a);
    const double length = (project(camera_, pb) - project(camera_, pa)).norm();
    const int count = static_cast<int>(length) + 1;
    for (int k = 0; k <= count; ++k) {
      const double f = static_cast<double>(k) / count;
      const double u = f * pa.z() / ((1.0 - f) * pb.z() + f * pa.z());
      const Eigen::Vector3d p = pa + u * (pb - pa);
      if (point_is_hidden(faces, edge, p)) points.push_back(project(camera_, p));
    }
  }
  return points;
}

// Sites along the visible parts of the visible edges, the cylinders' limbs and the circles, at cMo_.
void EdgeTracker::sample_sites(std::vector<Sample>& samples) const {
  samples.clear();
  const int half_mask = parameters_.mask_size / 2;  // whole pixels either side of the centre
  const double margin = half_mask + parameters_.range + 2;
  const auto faces = faces_in_camera(geometry_, cMo_);
  const std::vector<VisibleSegment> segments = visible_segments(geometry_, face_visible_, cMo_, camera_, parameters_, margin);
  const std::vector<Eigen::Vector2d> hidden = hidden_edge_points(segments, faces);
  for (const VisibleSegment& segment : segments) {
    const ModelEdge& edge = geometry_.edges[static_cast<std::size_t>(segment.edge)];
    sample_segment(segment.edge, cMo_ * edge.first, cMo_ * edge.second, segment.t0, segment.t1, edge, faces, hidden,
                   samples);
  }
  static const ModelEdge kNoFaces;
  for (std::size_t c = 0; c < cylinders_.size(); ++c) {
    for (int side = 0; side < 2; ++side) {
      Eigen::Vector3d a;
      Eigen::Vector3d b;
      if (!visible_limb(c, side, margin, a, b)) continue;
      // t runs along the clipped limb here: the limb slides over the surface as the camera moves,
      // so the clipped ends are as good a reference for the contrast memory as the axis ends.
      const int feature = static_cast<int>(geometry_.edges.size() + 2 * c) + side;
      sample_segment(feature, a, b, 0.0, 1.0, kNoFaces, faces, hidden, samples);
    }
  }
  for (std::size_t k = 0; k < circles_.size(); ++k) sample_circle(k, margin, faces, samples);
}

EdgeObservation EdgeTracker::observation_of(int feature, const Eigen::Vector2d& pixel) const {
  EdgeObservation o;
  o.x = camera_.normalised_x(pixel.x());
  o.y = camera_.normalised_y(pixel.y());
  const std::size_t edges = geometry_.edges.size();
  if (static_cast<std::size_t>(feature) < edges) {
    o.a_o = geometry_.edges[static_cast<std::size_t>(feature)].first;
    o.b_o = geometry_.edges[static_cast<std::size_t>(feature)].second;
    return o;
  }
  const std::size_t limbs = 2 * cylinders_.size();
  if (static_cast<std::size_t>(feature) >= edges + limbs) {
    const ModelCircle& circle = circles_[static_cast<std::size_t>(feature) - edges - limbs];
    o.a_o = circle.centre;
    o.b_o = circle.normal;
    o.radius = circle.radius;
    o.kind = EdgeKind::circle;
    return o;
  }
  const std::size_t c = (static_cast<std::size_t>(feature) - edges) / 2;
  o.a_o = points_[static_cast<std::size_t>(cylinders_[c].axis_first)];
  o.b_o = points_[static_cast<std::size_t>(cylinders_[c].axis_second)];
  o.radius = cylinders_[c].radius;
  o.kind = EdgeKind::limb;
  o.limb_side = static_cast<int>((static_cast<std::size_t>(feature) - edges) % 2);
  return o;
}

FrameQuality EdgeTracker::grade(const PoseEstimate& estimate, int sampled) const {
  FrameQuality q;
  q.sites_sampled = sampled;
  q.sites = static_cast<int>(estimate.residuals.size());
  q.inliers = estimate.inliers;
  q.points = static_cast<int>(estimate.point_residuals.size() / 2);
  q.point_inliers = estimate.point_inliers;
  q.residual_px = estimate.residual_rms * camera_.px;
  q.iterations = estimate.iterations;
  const bool finite = estimate.cMo.matrix().allFinite() && estimate.cMo.translation().z() > parameters_.near_clip;
  // A tracked point counts as one feature, as a site does.
  const int features = q.sites + q.points;
  const bool enough =
      features >= failure_.min_sites && q.inliers + q.point_inliers >= failure_.min_inlier_ratio * features;
  q.status = estimate.valid && finite && enough && q.residual_px <= failure_.max_residual_px ? TrackingStatus::ok
                                                                                               : TrackingStatus::lost;
  return q;
}

EdgeTracker::Pass EdgeTracker::run_pass(const cv::Mat& gray, const std::vector<PointObservation>& points) const {
  Pass pass;
  const auto start = Clock::now();
  sample_sites(pass.samples);
  std::vector<EdgeObservation> observations;
  pass.match_of_sample.assign(pass.samples.size(), -1);
  observations.reserve(pass.samples.size());
  for (std::size_t i = 0; i < pass.samples.size(); ++i) {
    const Sample& sample = pass.samples[i];
    const MovingEdgeMatch match =
        search_moving_edge(gray, masks_, parameters_, {sample.pixel, sample.normal, sample.memory.contrast});
    if (!match.found) continue;
    EdgeObservation observation = observation_of(sample.edge, match.pixel);
    if (match.has_second) {
      observation.has_second = true;
      observation.x2 = camera_.normalised_x(match.second_pixel.x());
      observation.y2 = camera_.normalised_y(match.second_pixel.y());
      pass.second_matches.emplace_back(match.second_pixel, match.second_contrast);
    } else {
      pass.second_matches.emplace_back(match.pixel, match.contrast);
    }
    observations.push_back(observation);
    pass.match_of_sample[i] = static_cast<int>(pass.sites.size());
    pass.sites.push_back({sample.edge, sample.t, match.pixel, match.contrast, 0.0});
  }
  pass.moving_edges_ms = milliseconds_since(start);
  const auto pose_start = Clock::now();
  pass.estimate = consistent_pose(observations, points, pass.sites);
  pass.pose_ms = milliseconds_since(pose_start);
  return pass;
}

// The robust pose, then the edge-level test (edge_consistency): while a feature's sites disagree
// as a group with the pose the other features give, that feature is dropped for this frame and the
// pose estimated again from the same start. Its sites keep weight 0 (outliers: their contrast is
// not renewed). At most kMaxDroppedFeatures: the test needs most of the model to be right.
PoseEstimate EdgeTracker::consistent_pose(const std::vector<EdgeObservation>& observations,
                                          const std::vector<PointObservation>& points,
                                          const std::vector<TrackedSite>& sites) const {
  std::vector<std::size_t> kept(observations.size());
  for (std::size_t i = 0; i < kept.size(); ++i) kept[i] = i;
  std::vector<EdgeObservation> subset = observations;
  PoseEstimate estimate = estimate_pose(subset, points, cMo_, estimator_);
  std::vector<int> features;
  std::vector<double> positions;
  for (int round = 0; round < kMaxDroppedFeatures && estimate.valid; ++round) {
    features.clear();
    positions.clear();
    for (std::size_t i : kept) {
      features.push_back(sites[i].edge);
      positions.push_back(sites[i].t);
    }
    const FeatureInconsistency worst =
        most_inconsistent_feature(subset, features, positions, estimate, estimator_, consistency_);
    if (worst.feature < 0) break;
    std::vector<std::size_t> next;
    subset.clear();
    for (std::size_t i : kept) {
      if (sites[i].edge == worst.feature) continue;
      next.push_back(i);
      subset.push_back(observations[i]);
    }
    PoseEstimate retry = estimate_pose(subset, points, cMo_, estimator_);
    if (!retry.valid) break;
    kept = std::move(next);
    estimate = std::move(retry);
  }
  if (kept.size() == observations.size()) return estimate;
  // Back to one entry per observation, the dropped ones outliers.
  PoseEstimate full = estimate;
  observation_distances(observations, estimate.cMo, full.residuals);
  full.weights.assign(observations.size(), 0.0);
  full.used_second.assign(observations.size(), 0);
  for (std::size_t k = 0; k < kept.size(); ++k) {
    full.weights[kept[k]] = estimate.weights[k];
    full.used_second[kept[k]] = estimate.used_second[k];
    full.residuals[kept[k]] = estimate.residuals[k];
  }
  return full;
}

// The face points moved from the previous image into this one, and the pose they give alone,
// from which this frame's edges are then searched: a motion beyond the Moving Edges' range is
// still within KLT's pyramid.
std::vector<PointObservation> EdgeTracker::track_points(const cv::Mat& gray) {
  if (previous_.empty() || previous_.size() != gray.size()) return {};
  face_points_.track(previous_, gray);
  face_points_.drop_hidden(face_visible_, cMo_);
  std::vector<PointObservation> points = face_points_.observations();
  if (points.size() < kMinPredictingPoints) return points;
  const PoseEstimate predicted = estimate_pose({}, points, cMo_, estimator_);
  if (predicted.valid && predicted.cMo.matrix().allFinite() && predicted.cMo.translation().z() > parameters_.near_clip) {
    cMo_ = predicted.cMo;
  }
  return points;
}

// After a good frame: the points the fit rejected go, the others are anchored again at the new
// pose (each gets the model point under its pixel), and faces short of points get new ones. The
// points then measure how the object moved since the last frame, not where it is: KLT drifts a
// little at every frame, and model points fixed once would carry that drift into the pose
// (measured on the box sequence: 0.1 px a frame, 1–2 px after 15 frames; docs/tracker.md).
// After a lost frame every point goes: they may have followed anything.
void EdgeTracker::update_points(const cv::Mat& gray, const PoseEstimate& estimate, bool ok) {
  if (!ok) {
    face_points_.clear();
    return;
  }
  face_points_.drop_rejected(estimate.point_weights);
  face_points_.drop_hidden(face_visible_, cMo_);
  face_points_.reanchor(cMo_);
  face_points_.refresh(gray, face_visible_, cMo_);
}

FrameQuality EdgeTracker::track(const cv::Mat& gray) {
  const auto points_start = Clock::now();
  const std::vector<PointObservation> points = hybrid() ? track_points(gray) : std::vector<PointObservation>{};
  const double points_ms = milliseconds_since(points_start);
  update_face_visibility(geometry_, cMo_, parameters_, face_visible_);
  hide_thin_faces(geometry_, cMo_, camera_, kMinFaceWidthPx, face_visible_);
  Pass pass = run_pass(gray, points);
  FrameQuality quality = grade(pass.estimate, static_cast<int>(pass.samples.size()));
  quality.points_ms = points_ms;
  quality.moving_edges_ms = pass.moving_edges_ms;
  quality.pose_ms = pass.pose_ms;
  const bool ok = quality.status == TrackingStatus::ok;
  if (ok) {
    for (std::size_t i = 0; i < pass.sites.size(); ++i) {
      pass.sites[i].weight = pass.estimate.weights[i];
      if (pass.estimate.used_second[i] != 0) {  // the pose chose the runner-up: it is this site's edge
        pass.sites[i].pixel = pass.second_matches[i].first;
        pass.sites[i].contrast = pass.second_matches[i].second;
      }
    }
    cMo_ = pass.estimate.cMo;
    last_good_ = cMo_;
  } else {
    cMo_ = last_good_;  // re-initialise: the next frame starts again from the last good pose
  }
  sites_ = std::move(pass.sites);
  remember_contrasts(pass.samples, pass.match_of_sample, pass.estimate, ok);
  if (hybrid()) {
    const auto refresh_start = Clock::now();
    update_points(gray, pass.estimate, ok);
    gray.copyTo(previous_);
    quality.refresh_ms = milliseconds_since(refresh_start);
  }
  return quality;
}

}  // namespace vservo::tracker
