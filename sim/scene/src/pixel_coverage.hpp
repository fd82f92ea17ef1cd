// Exact coverage of one pixel square by a half-plane, for pixels crossed by a single straight
// edge: the renderer's analytic antialiasing. Private to the renderer.
#pragma once

#include <Eigen/Core>

namespace vservo::sim::scene {

// Whether segment ab meets the square of pixel (u, v), [u − ½, u + ½] × [v − ½, v + ½]
// (Liang–Barsky clipping).
bool segment_meets_pixel(const Eigen::Vector2d& a, const Eigen::Vector2d& b, int u, int v);

// The part of pixel (u, v) left of the directed line a → b (cross(b − a, p − a) > 0): its area
// (the pixel has area 1) and the centroids of both parts (of the whole pixel for an empty part).
struct PixelSplit {
  double left_area = 0.0;
  Eigen::Vector2d left_centroid, right_centroid;
};
PixelSplit split_pixel(const Eigen::Vector2d& a, const Eigen::Vector2d& b, int u, int v);

}  // namespace vservo::sim::scene
