#include "vservo/sim/planar/planar_object.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace vservo::sim {

void PlanarObject::validate() const {
  if (!std::isfinite(grey)) throw std::invalid_argument("PlanarObject.grey must be finite");
  try {
    texture.validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("PlanarObject.texture: ") + e.what());
  }
  if (is_bitmap()) {
    if (!polygons.empty()) throw std::invalid_argument("PlanarObject: give polygons or a bitmap, not both");
    if (!(std::isfinite(bitmap_pixel_size) && bitmap_pixel_size > 0.0)) {
      throw std::invalid_argument("PlanarObject.bitmap_pixel_size must be positive and finite");
    }
    if (!bitmap_origin.allFinite()) throw std::invalid_argument("PlanarObject.bitmap_origin must be finite");
    return;
  }
  for (std::size_t k = 0; k < polygons.size(); ++k) {
    const std::string ring = "PlanarObject.polygons[" + std::to_string(k) + "]";
    if (polygons[k].size() < 3) throw std::invalid_argument(ring + " has fewer than 3 vertices");
    for (const Eigen::Vector2d& p : polygons[k]) {
      if (!p.allFinite()) throw std::invalid_argument(ring + " has a non-finite vertex");
    }
  }
}

PlanarObject polygon_object(std::vector<Eigen::Vector2d> ring, double grey) {
  std::vector<std::vector<Eigen::Vector2d>> rings;
  rings.push_back(std::move(ring));
  return polygon_object(std::move(rings), grey);
}

PlanarObject polygon_object(std::vector<std::vector<Eigen::Vector2d>> rings, double grey) {
  PlanarObject object;
  object.polygons = std::move(rings);
  object.grey = grey;
  object.validate();
  return object;
}

PlanarObject bitmap_object(const cv::Mat1b& bitmap, double pixel_size, double grey) {
  PlanarObject object;
  object.bitmap = bitmap.clone();
  object.bitmap_pixel_size = pixel_size;
  object.bitmap_origin = -0.5 * pixel_size * Eigen::Vector2d(bitmap.cols, bitmap.rows);
  object.grey = grey;
  if (bitmap.empty()) throw std::invalid_argument("bitmap_object: the bitmap is empty");
  object.validate();
  return object;
}

PlanarObject ellipse_object(double a, double b, int segments, double grey) {
  if (!(a > 0.0 && b > 0.0)) throw std::invalid_argument("ellipse_object: the semi-axes a and b must be positive");
  if (segments < 3) throw std::invalid_argument("ellipse_object: segments must be at least 3");
  std::vector<Eigen::Vector2d> ring;
  for (int k = 0; k < segments; ++k) {
    const double angle = 2.0 * M_PI * k / segments;
    ring.emplace_back(a * std::cos(angle), b * std::sin(angle));
  }
  return polygon_object(std::move(ring), grey);
}

PlanarObject rectangle_object(double w, double h, double grey) {
  if (!(w > 0.0 && h > 0.0)) throw std::invalid_argument("rectangle_object: the width w and height h must be positive");
  return polygon_object({{-w / 2, -h / 2}, {w / 2, -h / 2}, {w / 2, h / 2}, {-w / 2, h / 2}}, grey);
}

PlanarObject textured_rectangle_object(const PlanarTexture& texture) {
  if (texture.empty()) throw std::invalid_argument("textured_rectangle_object: the texture is empty");
  texture.validate();
  const Eigen::Vector2d lo = texture.origin;
  const Eigen::Vector2d hi = lo + Eigen::Vector2d(texture.width(), texture.height());
  PlanarObject object = polygon_object({{lo.x(), lo.y()}, {hi.x(), lo.y()}, {hi.x(), hi.y()}, {lo.x(), hi.y()}});
  object.texture = texture;
  return object;
}

}  // namespace vservo::sim
