// A planar object of arbitrary shape on the plane z = 0 of its own frame (metres): either polygons
// (even–odd: a ring inside another is a hole, one inside that a part again) or a binary bitmap
// texture, of one uniform grey level or with a grey-level texture mapped onto its plane.
#pragma once

#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "vservo/sim/planar/planar_texture.hpp"

namespace vservo::sim {

struct PlanarObject {
  // Rings of ≥ 3 vertices, any orientation, simple and mutually non-crossing (nested is fine).
  std::vector<std::vector<Eigen::Vector2d>> polygons;
  // Optional, instead of polygons: texel (column i, row j) ≠ 0 is the square
  // [ox + i s, ox + (i+1) s] × [oy + j s, oy + (j+1) s], s = bitmap_pixel_size, (ox, oy) = origin.
  cv::Mat1b bitmap;
  double bitmap_pixel_size = 0.0;
  Eigen::Vector2d bitmap_origin = Eigen::Vector2d::Zero();
  double grey = 220.0;  // the object's grey level before lighting
  // Optional: where it covers the object, the texture's grey level replaces `grey` (the outline,
  // and so the coverage and the moments, stay those of the polygons or the bitmap).
  PlanarTexture texture;

  bool is_bitmap() const { return !bitmap.empty(); }
  // Throws std::invalid_argument naming the field: polygons and a bitmap both given, a ring of
  // fewer than 3 vertices or a non-finite vertex, a non-positive texel size, a non-finite grey, an
  // invalid texture (PlanarTexture::validate).
  void validate() const;
};

PlanarObject polygon_object(std::vector<Eigen::Vector2d> ring, double grey = 220.0);
PlanarObject polygon_object(std::vector<std::vector<Eigen::Vector2d>> rings, double grey = 220.0);
// The bitmap centred on the object origin, texels of `pixel_size` metres.
PlanarObject bitmap_object(const cv::Mat1b& bitmap, double pixel_size, double grey = 220.0);
// The polygon of `segments` vertices inscribed in the ellipse of semi-axes a (x) and b (y): its
// moments, not the ellipse's, are the exact ones.
PlanarObject ellipse_object(double a, double b, int segments, double grey = 220.0);
// Width w along x, height h along y, centred on the origin.
PlanarObject rectangle_object(double w, double h, double grey = 220.0);
// The rectangle the texture covers, textured: a textured plate whose every pixel shows the texture.
PlanarObject textured_rectangle_object(const PlanarTexture& texture);

}  // namespace vservo::sim
