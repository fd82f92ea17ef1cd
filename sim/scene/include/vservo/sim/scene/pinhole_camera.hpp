// The ideal camera of the synthetic sequences: pinhole, no distortion, pixel (u, v) = (column, row)
// with its centre at those integer coordinates (the convention of host/camera_intrinsics.hpp), so
// u = u0 + px X/Z and v = v0 + py Y/Z for a point (X, Y, Z) of the camera frame (Z forward, Y down).
#pragma once

#include <Eigen/Core>

namespace vservo::sim::scene {

struct PinholeCamera {
  double px = 600.0;
  double py = 600.0;
  double u0 = 319.5;
  double v0 = 239.5;
  int width = 640;
  int height = 480;

  Eigen::Vector2d project(const Eigen::Vector3d& c) const {
    return {u0 + px * c.x() / c.z(), v0 + py * c.y() / c.z()};
  }
  // Direction (x, y, 1) of the ray through image point (u, v); a point at depth Z on it is Z·ray.
  Eigen::Vector3d ray(double u, double v) const { return {(u - u0) / px, (v - v0) / py, 1.0}; }
};

// The camera of a W×H sequence: focal length 600 px at 640 px width, scaled with the width so the
// field of view stays the same; principal point at the image centre ((W − 1)/2, (H − 1)/2).
inline PinholeCamera camera_for_size(int width, int height) {
  PinholeCamera c;
  c.px = c.py = 600.0 * width / 640.0;
  c.u0 = (width - 1) / 2.0;
  c.v0 = (height - 1) / 2.0;
  c.width = width;
  c.height = height;
  return c;
}

}  // namespace vservo::sim::scene
