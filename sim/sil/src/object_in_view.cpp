#include "vservo/sil/object_in_view.hpp"

#include <opencv2/imgproc.hpp>

#include "vservo/sil/simulated_camera.hpp"

namespace vservo::sil {

namespace {

// The corners of the bounding box of a bitmap's foreground texels: inside the image, they hold
// all of the object between them (a planar box projects to a convex quadrilateral).
std::vector<Eigen::Vector3d> bitmap_box(const sim::PlanarObject& object) {
  std::vector<cv::Point> texels;
  cv::findNonZero(object.bitmap, texels);
  if (texels.empty()) return {};
  const cv::Rect box = cv::boundingRect(texels);
  const double s = object.bitmap_pixel_size;
  const Eigen::Vector2d lo = object.bitmap_origin + s * Eigen::Vector2d(box.x, box.y);
  const Eigen::Vector2d hi = object.bitmap_origin + s * Eigen::Vector2d(box.x + box.width, box.y + box.height);
  return {{lo.x(), lo.y(), 0.0}, {hi.x(), lo.y(), 0.0}, {hi.x(), hi.y(), 0.0}, {lo.x(), hi.y(), 0.0}};
}

}  // namespace

ObjectInView::ObjectInView(const Scenario& scenario) : camera_(sim_camera(scenario.camera)) {
  const SimulatedCamera camera(scenario, {});
  for (const std::vector<Eigen::Vector3d>& ring : camera.object_outlines()) {
    points_.insert(points_.end(), ring.begin(), ring.end());
  }
  if (camera.scene().object.is_bitmap()) points_ = bitmap_box(camera.scene().object);
  if (scenario.measurement == MeasurementKind::points) {
    for (const Eigen::Vector2d& p : scenario.points.points) points_.emplace_back(p.x(), p.y(), 0.0);
  }
}

bool ObjectInView::operator()(const Pose<double>& cMo, double margin_px) const {
  constexpr double kNearPlane = 1e-3;  // metres: a vertex this close to the camera plane is not seen
  for (const Eigen::Vector3d& p : points_) {
    const Eigen::Vector3d c = cMo * p;
    if (!(c.z() > kNearPlane)) return false;
    const Eigen::Vector2d uv = camera_.project(c);
    if (!(uv.x() >= margin_px && uv.x() <= camera_.width - 1 - margin_px && uv.y() >= margin_px &&
          uv.y() <= camera_.height - 1 - margin_px)) {
      return false;
    }
  }
  return !points_.empty();
}

}  // namespace vservo::sil
