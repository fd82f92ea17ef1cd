#include "vservo/tracker/face_points.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "vservo/tracker/visible_edges.hpp"

namespace vservo::tracker {
namespace {

// Points keep this far inside their face's image: a KLT window across the face's border would
// follow the background or the neighbouring face as well.
constexpr int kFaceBorderPx = 6;
// Points keep this far from the image border, where the window leaves the image.
constexpr int kImageBorderPx = 10;
// The KLT crop reaches this far around the points: the pyramid's reach (7 · 2² = 28 px) plus the
// window. The crop's area is most of KLT's cost.
constexpr int kTrackingReachPx = 40;
// A face left short of points by a detection is searched again only this many frames later: its
// texture is unlikely to change sooner, and a search costs as much as tracking.
constexpr int kRetryFrames = 10;
// Shi–Tomasi: corners within 1 % of the face's strongest, over 3×3 blocks.
constexpr double kCornerQuality = 0.01;
constexpr int kCornerBlock = 3;

// The smaller eigenvalue of the structure tensor (1/N) Σ ∇I ∇Iᵀ over the (2h + 1)² window at
// `pixel` (central differences, grey levels per pixel, squared); 0 when the window leaves the image.
// Lucas–Kanade's position error along the weaker direction is σ_noise / √(N λ_min).
double min_gradient_eigenvalue(const cv::Mat1b& image, cv::Point pixel, int h) {
  if (pixel.x - h < 1 || pixel.y - h < 1 || pixel.x + h >= image.cols - 1 || pixel.y + h >= image.rows - 1) return 0.0;
  double xx = 0.0;
  double yy = 0.0;
  double xy = 0.0;
  for (int v = pixel.y - h; v <= pixel.y + h; ++v) {
    for (int u = pixel.x - h; u <= pixel.x + h; ++u) {
      const double gx = 0.5 * (image(v, u + 1) - image(v, u - 1));
      const double gy = 0.5 * (image(v + 1, u) - image(v - 1, u));
      xx += gx * gx;
      yy += gy * gy;
      xy += gx * gy;
    }
  }
  const double n = (2.0 * h + 1.0) * (2.0 * h + 1.0);
  const double half_trace = 0.5 * (xx + yy) / n;
  const double d = std::hypot(0.5 * (xx - yy) / n, xy / n);
  return half_trace - d;
}

// G₁ * I − B₉ * I + 128: the image smoothed as KLT wants it (σ = 1 px, see klt_tracking.hpp),
// about its mean over 9 × 9 pixels. A face's shading changes as it turns to the light; in the
// original image that change biases Lucas–Kanade's translation (measured on the fast textured
// box: 11 frames lost without the mean removed, none with it).
cv::Mat1b local_contrast(const cv::Mat1b& image) {
  cv::Mat1b smooth;
  cv::GaussianBlur(image, smooth, cv::Size(5, 5), 1.0);
  cv::Mat1b mean;
  cv::blur(image, mean, cv::Size(9, 9));
  cv::Mat1b out;
  cv::addWeighted(smooth, 1.0, mean, -1.0, 128.0, out);
  return out;
}

cv::Rect bounding_rect_of(const std::vector<cv::Point2f>& pixels) {
  float x0 = pixels.front().x;
  float x1 = x0;
  float y0 = pixels.front().y;
  float y1 = y0;
  for (const cv::Point2f& p : pixels) {
    x0 = std::min(x0, p.x);
    x1 = std::max(x1, p.x);
    y0 = std::min(y0, p.y);
    y1 = std::max(y1, p.y);
  }
  return cv::Rect(cv::Point(static_cast<int>(std::floor(x0)), static_cast<int>(std::floor(y0))),
                  cv::Point(static_cast<int>(std::ceil(x1)) + 1, static_cast<int>(std::ceil(y1)) + 1));
}

// True when the KLT window at `pixel` sees only its own face: the corners of the square of half
// side kFaceBorderPx around it, back-projected onto the face, are all in front of every other face.
// A window across another face's outline (the object hiding part of itself) follows that outline.
bool window_is_clear(const ModelFace& face, int index, const Pose<double>& cMo, const CameraIntrinsics& camera,
                     const std::vector<CameraFace>& faces, const cv::Point2f& pixel) {
  ModelEdge own;
  own.faces = {index};
  const auto b = static_cast<float>(kFaceBorderPx);
  for (const cv::Point2f offset : {cv::Point2f(-b, -b), cv::Point2f(b, -b), cv::Point2f(-b, b), cv::Point2f(b, b)}) {
    Eigen::Vector3d corner_o;
    if (!back_project_to_face(face, cMo, camera, pixel + offset, corner_o)) return false;
    if (point_is_hidden(faces, own, cMo * corner_o)) return false;
  }
  return true;
}

}  // namespace

points::KltParameters face_point_klt_parameters() {
  points::KltParameters klt;
  klt.window_size = 15;
  klt.pyramid_levels = 2;
  klt.max_iterations = 10;  // per level; 30 costs more and was no better on the fast textured box
  klt.presmooth_sigma_px = 0.0;  // local_contrast smooths
  return klt;
}

bool back_project_to_face(const ModelFace& face, const Pose<double>& cMo, const CameraIntrinsics& camera,
                          const cv::Point2f& pixel, Eigen::Vector3d& point_o) {
  const Eigen::Vector3d ray(camera.normalised_x(pixel.x), camera.normalised_y(pixel.y), 1.0);
  const Eigen::Vector3d normal_c = cMo.linear() * face.normal;
  const double offset = normal_c.dot(cMo * face.centroid);
  const double along = normal_c.dot(ray);
  if (std::abs(along) < 1e-9) return false;
  const double depth = offset / along;
  if (!(depth > 0.0) || !std::isfinite(depth)) return false;
  point_o = cMo.inverse() * Eigen::Vector3d(depth * ray);
  return true;
}

FacePoints::FacePoints(const ModelGeometry& geometry, const CameraIntrinsics& camera,
                       const TrackerParameters& parameters)
    : geometry_(geometry), camera_(camera), parameters_(parameters), klt_(face_point_klt_parameters()) {}

// KLT on the crop around the points that holds every place they can reach: the pyramids and the
// smoothing then cost in proportion to the object's image, not the camera's.
void FacePoints::track(const cv::Mat1b& previous, const cv::Mat1b& next) {
  if (points_.empty()) return;
  std::vector<cv::Point2f> pixels;
  for (const FacePoint& p : points_) pixels.push_back(p.pixel);
  const cv::Rect crop = (bounding_rect_of(pixels) + cv::Size(2 * kTrackingReachPx, 2 * kTrackingReachPx) -
                         cv::Point(kTrackingReachPx, kTrackingReachPx)) &
                        cv::Rect(0, 0, next.cols, next.rows);
  const cv::Point2f offset(static_cast<float>(crop.x), static_cast<float>(crop.y));
  for (cv::Point2f& p : pixels) p -= offset;
  const std::vector<points::PointTrack> tracks =
      points::track_klt(local_contrast(previous(crop)), local_contrast(next(crop)), pixels, klt_);
  std::vector<FacePoint> kept;
  for (std::size_t i = 0; i < points_.size(); ++i) {
    if (tracks[i].status != points::TrackStatus::tracked) continue;
    kept.push_back(points_[i]);
    kept.back().pixel = tracks[i].position + offset;
  }
  points_ = std::move(kept);
}

void FacePoints::drop_hidden(const std::vector<bool>& face_visible, const Pose<double>& cMo) {
  const std::vector<CameraFace> faces = faces_in_camera(geometry_, cMo);
  std::vector<FacePoint> kept;
  for (const FacePoint& p : points_) {
    const auto f = static_cast<std::size_t>(p.face);
    if (!face_visible[f] || !window_is_clear(geometry_.faces[f], p.face, cMo, camera_, faces, p.pixel)) continue;
    kept.push_back(p);
  }
  points_ = std::move(kept);
}

void FacePoints::drop_rejected(const std::vector<double>& point_weights) {
  if (point_weights.size() != 2 * points_.size()) return;
  std::vector<FacePoint> kept;
  for (std::size_t i = 0; i < points_.size(); ++i) {
    if (point_weights[2 * i] > 0.0 && point_weights[2 * i + 1] > 0.0) kept.push_back(points_[i]);
  }
  points_ = std::move(kept);
}

void FacePoints::reanchor(const Pose<double>& cMo) {
  std::vector<FacePoint> kept;
  for (FacePoint p : points_) {
    if (back_project_to_face(geometry_.faces[static_cast<std::size_t>(p.face)], cMo, camera_, p.pixel, p.point_o)) {
      kept.push_back(p);
    }
  }
  points_ = std::move(kept);
}

void FacePoints::refresh(const cv::Mat1b& image, const std::vector<bool>& face_visible, const Pose<double>& cMo) {
  ++frame_;
  retry_at_.resize(geometry_.faces.size(), 0);
  std::vector<int> count(geometry_.faces.size(), 0);
  for (const FacePoint& p : points_) ++count[static_cast<std::size_t>(p.face)];
  for (std::size_t f = 0; f < geometry_.faces.size(); ++f) {
    if (!face_visible[f]) retry_at_[f] = 0;  // seen again: searched at once
    if (!face_visible[f] || count[f] >= parameters_.min_face_points || frame_ < retry_at_[f]) continue;
    detect_on_face(image, static_cast<int>(f), cMo, count[f]);
    if (points_of(static_cast<int>(f)) < parameters_.min_face_points) retry_at_[f] = frame_ + kRetryFrames;
  }
}

int FacePoints::points_of(int face) const {
  return static_cast<int>(std::count_if(points_.begin(), points_.end(), [face](const FacePoint& p) { return p.face == face; }));
}

// The face's projected polygon; false when a vertex is not in front of the near plane.
bool FacePoints::image_of_face(int face, const Pose<double>& cMo, std::vector<cv::Point>& polygon) const {
  polygon.clear();
  for (const Eigen::Vector3d& v : geometry_.faces[static_cast<std::size_t>(face)].vertices) {
    const Eigen::Vector3d c = cMo * v;
    if (c.z() <= parameters_.near_clip) return false;
    polygon.emplace_back(static_cast<int>(std::lround(camera_.u0 + camera_.px * c.x() / c.z())),
                         static_cast<int>(std::lround(camera_.v0 + camera_.py * c.y() / c.z())));
  }
  return true;
}

// Shi–Tomasi corners in the face's image shrunk by kFaceBorderPx (its outline drawn over the mask
// that wide), away from the face's points, each back-projected onto the face and kept when no other
// face hides it.
void FacePoints::detect_on_face(const cv::Mat1b& image, int face, const Pose<double>& cMo, int have) {
  const int wanted = parameters_.max_face_points - have;
  std::vector<cv::Point> polygon;
  if (wanted <= 0 || !image_of_face(face, cMo, polygon)) return;
  const cv::Rect inner(kImageBorderPx, kImageBorderPx, image.cols - 2 * kImageBorderPx, image.rows - 2 * kImageBorderPx);
  const cv::Rect box = cv::boundingRect(polygon) & inner;
  if (box.width < 2 * kFaceBorderPx || box.height < 2 * kFaceBorderPx) return;
  for (cv::Point& p : polygon) p -= box.tl();
  cv::Mat1b mask(box.size(), 0);
  cv::fillPoly(mask, std::vector<std::vector<cv::Point>>{polygon}, cv::Scalar(255));
  cv::polylines(mask, std::vector<std::vector<cv::Point>>{polygon}, true, cv::Scalar(0), 2 * kFaceBorderPx + 1);
  const int spacing = static_cast<int>(std::lround(parameters_.point_spacing_px));
  for (const FacePoint& p : points_) {
    if (p.face == face) cv::circle(mask, cv::Point(cvRound(p.pixel.x) - box.x, cvRound(p.pixel.y) - box.y), spacing, 0, -1);
  }
  std::vector<cv::Point2f> corners;
  cv::goodFeaturesToTrack(image(box), corners, wanted, kCornerQuality, parameters_.point_spacing_px, mask, kCornerBlock);
  const std::vector<CameraFace> faces = faces_in_camera(geometry_, cMo);
  ModelEdge own;
  own.faces = {face};
  const double floor = parameters_.point_min_gradient * parameters_.point_min_gradient;
  std::vector<FacePoint> found;
  for (const cv::Point2f& corner : corners) {
    FacePoint p;
    p.face = face;
    p.pixel = corner + cv::Point2f(static_cast<float>(box.x), static_cast<float>(box.y));
    if (min_gradient_eigenvalue(image, cv::Point(cvRound(p.pixel.x), cvRound(p.pixel.y)), klt_.window_size / 2) < floor) {
      continue;
    }
    const ModelFace& model_face = geometry_.faces[static_cast<std::size_t>(face)];
    if (!back_project_to_face(model_face, cMo, camera_, p.pixel, p.point_o)) continue;
    if (point_is_hidden(faces, own, cMo * p.point_o) || !window_is_clear(model_face, face, cMo, camera_, faces, p.pixel)) {
      continue;
    }
    found.push_back(p);
  }
  // A face is tracked by its points only when its texture holds enough of them: a few isolated
  // corners on a weakly textured face are too few for Tukey's scale to tell their failures.
  if (have + static_cast<int>(found.size()) < parameters_.min_face_points) return;
  points_.insert(points_.end(), found.begin(), found.end());
}

std::vector<PointObservation> FacePoints::observations() const {
  std::vector<PointObservation> observations;
  observations.reserve(points_.size());
  for (const FacePoint& p : points_) {
    observations.push_back({p.point_o, camera_.normalised_x(p.pixel.x), camera_.normalised_y(p.pixel.y)});
  }
  return observations;
}

}  // namespace vservo::tracker
