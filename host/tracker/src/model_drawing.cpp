#include "vservo/tracker/model_drawing.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "vservo/tracker/visible_edges.hpp"

namespace vservo::tracker {
namespace {

cv::Point2d to_pixel(const CameraIntrinsics& camera, const Eigen::Vector3d& p) {
  return {camera.u0 + camera.px * p.x() / p.z(), camera.v0 + camera.py * p.y() / p.z()};
}

// Hidden parts are found by the depth test at points `kStepPx` apart along the segment.
constexpr double kStepPx = 3.0;
// cv::line and cv::circle take coordinates with kShift fractional bits.
constexpr int kShift = 4;
constexpr double kFixed = 16.0;

// The edges whose faces are `face_visible` (at the tracker's pose), minus the parts other faces
// hide, then the cylinders' limbs and the circles' rims the tracker sees at its pose.
void draw_visible_model(cv::Mat& image, const EdgeTracker& tracker, const std::vector<bool>& face_visible,
                        const cv::Scalar& colour, int thickness_px) {
  const Pose<double>& cMo = tracker.pose();
  const CameraIntrinsics& camera = tracker.camera();
  const ModelGeometry& geometry = tracker.geometry();
  const auto segments = visible_segments(geometry, face_visible, cMo, camera, tracker.parameters(), 0.0);
  const auto faces = faces_in_camera(geometry, cMo);
  const auto line = [&](const Eigen::Vector3d& p0, const Eigen::Vector3d& p1) {
    cv::line(image, to_pixel(camera, p0) * kFixed, to_pixel(camera, p1) * kFixed, colour, thickness_px, cv::LINE_AA,
             kShift);
  };
  for (const VisibleSegment& segment : segments) {
    const ModelEdge& edge = geometry.edges[static_cast<std::size_t>(segment.edge)];
    const Eigen::Vector3d a = cMo * edge.first;
    const Eigen::Vector3d b = cMo * edge.second;
    const Eigen::Vector3d pa = a + segment.t0 * (b - a);
    const Eigen::Vector3d pb = a + segment.t1 * (b - a);
    const int steps = std::max(1, static_cast<int>(std::ceil(cv::norm(to_pixel(camera, pb) - to_pixel(camera, pa)) / kStepPx)));
    for (int k = 0; k < steps; ++k) {
      const double t = (k + 0.5) / steps;  // 3D parameter is close enough to the image one for drawing
      if (point_is_hidden(faces, edge, pa + t * (pb - pa))) continue;
      line(pa + (static_cast<double>(k) / steps) * (pb - pa), pa + (static_cast<double>(k + 1) / steps) * (pb - pa));
    }
  }
  for (std::size_t c = 0; c < tracker.cylinder_count(); ++c) {
    for (int side = 0; side < 2; ++side) {
      Eigen::Vector3d a;
      Eigen::Vector3d b;
      if (tracker.visible_limb(c, side, 0.0, a, b)) line(a, b);
    }
  }
  const int dot_radius = std::max(8, 8 * thickness_px);  // ½ px per pixel of line width, in 1/16 px
  for (std::size_t k = 0; k < tracker.circle_count(); ++k) {
    for (const Eigen::Vector3d& p : tracker.visible_rim(k, 0.0, kStepPx, faces)) {
      cv::circle(image, to_pixel(camera, p) * kFixed, dot_radius, colour, cv::FILLED, cv::LINE_AA, kShift);
    }
  }
}

}  // namespace

void draw_model(cv::Mat& image, const EdgeTracker& tracker, const cv::Scalar& colour, bool with_sites) {
  draw_visible_model(image, tracker, tracker.face_visibility(), colour, 1);
  if (!with_sites) return;
  for (const TrackedSite& site : tracker.sites()) {
    const cv::Scalar site_colour = site.weight > 0.5 ? cv::Scalar(255, 128, 0) : cv::Scalar(0, 0, 255);
    cv::circle(image, cv::Point(static_cast<int>(std::lround(site.pixel.x())), static_cast<int>(std::lround(site.pixel.y()))),
               1, site_colour, cv::FILLED);
  }
}

ModelDrawing::ModelDrawing(const CaoModel& model, const CameraIntrinsics& camera, const TrackerParameters& parameters)
    : tracker_(model, camera, parameters) {}

void ModelDrawing::draw(cv::Mat& image, const Pose<double>& cMo, const cv::Scalar& colour, int thickness_px) {
  tracker_.initialise(cMo);
  face_visible_.assign(tracker_.geometry().faces.size(), false);
  update_face_visibility(tracker_.geometry(), cMo, tracker_.parameters(), face_visible_);
  draw_visible_model(image, tracker_, face_visible_, colour, thickness_px);
}

}  // namespace vservo::tracker
