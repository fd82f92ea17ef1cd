#include "vservo/tracker/face_image_width.hpp"

#include <algorithm>
#include <limits>

namespace vservo::tracker {

double face_image_width(const ModelFace& face, const Pose<double>& cMo, const CameraIntrinsics& camera) {
  constexpr double kInfinite = std::numeric_limits<double>::infinity();
  std::vector<Eigen::Vector2d> image;
  image.reserve(face.vertices.size());
  for (const Eigen::Vector3d& v : face.vertices) {
    const Eigen::Vector3d p = cMo * v;
    if (!(p.z() > 0.0)) return kInfinite;
    image.emplace_back(camera.u0 + camera.px * p.x() / p.z(), camera.v0 + camera.py * p.y() / p.z());
  }
  double width = kInfinite;
  bool any_side = false;
  for (std::size_t i = 0; i < image.size(); ++i) {
    const Eigen::Vector2d side = image[(i + 1) % image.size()] - image[i];
    if (!(side.norm() > 0.0)) continue;
    any_side = true;
    const Eigen::Vector2d normal = Eigen::Vector2d(-side.y(), side.x()) / side.norm();
    double lo = kInfinite;
    double hi = -kInfinite;
    for (const Eigen::Vector2d& q : image) {
      lo = std::min(lo, normal.dot(q));
      hi = std::max(hi, normal.dot(q));
    }
    width = std::min(width, hi - lo);
  }
  return any_side ? width : 0.0;  // every vertex on one pixel: a point
}

void hide_thin_faces(const ModelGeometry& geometry, const Pose<double>& cMo, const CameraIntrinsics& camera,
                     double min_width_px, std::vector<bool>& visible) {
  for (std::size_t f = 0; f < geometry.faces.size() && f < visible.size(); ++f) {
    if (visible[f] && face_image_width(geometry.faces[f], cMo, camera) < min_width_px) visible[f] = false;
  }
}

}  // namespace vservo::tracker
