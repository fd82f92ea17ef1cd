// Test geometry: planar objects (polygons, point sets) in their own frame (plane z = 0), seen by a
// pinhole camera at pose cMo. A planar polygon projects to a polygon, so the image moments of
// what the camera sees are exact (polygon_moments) — the ground truth of the moment tests.
#pragma once

#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "vservo/common/point_moments.hpp"
#include "vservo/common/polygon_moments.hpp"
#include "vservo/common/se3.hpp"
#include "vservo/core/plane.hpp"
#include "vservo/sim/planar_shapes.hpp"

namespace vservo::test {

struct ImagePoints {
  std::vector<double> x;
  std::vector<double> y;
};

// Object-frame points (x, y, 0) → normalised image coordinates in camera pose cMo.
inline ImagePoints project(const Pose<double>& cMo, const std::vector<Eigen::Vector2d>& object) {
  ImagePoints image;
  for (const auto& p : object) {
    const Eigen::Vector3d c = cMo * Eigen::Vector3d(p.x(), p.y(), 0.0);
    image.x.push_back(c.x() / c.z());
    image.y.push_back(c.y() / c.z());
  }
  return image;
}

inline MomentSet<double> image_polygon_moments(const Pose<double>& cMo, const std::vector<Eigen::Vector2d>& object) {
  const ImagePoints image = project(cMo, object);
  return polygon_moments(image.x.data(), image.y.data(), image.x.size());
}

inline MomentSet<double> image_point_moments(const Pose<double>& cMo, const std::vector<Eigen::Vector2d>& object) {
  const ImagePoints image = project(cMo, object);
  return point_moments(image.x.data(), image.y.data(), image.x.size());
}

// 1/Z = A x + B y + C of the object plane z_o = 0 in the camera frame: normal n = R e_z, distance
// d = n·t (t the object origin in the camera frame), A = n_x/d, B = n_y/d, C = n_z/d.
inline Plane<double> object_plane(const Pose<double>& cMo) {
  const Eigen::Vector3d n = cMo.linear().col(2);
  const double d = n.dot(cMo.translation());
  return {n.x() / d, n.y() / d, n.z() / d};
}

// The camera moved with twist ξ (in its own frame) for unit time: c'Mo = exp(ξ)⁻¹ cMo.
inline Pose<double> move_camera(const Pose<double>& cMo, const Twist<double>& xi) {
  return twist_exp(xi).inverse() * cMo;
}

// Camera at distance `depth` looking at the object origin, then turned by the θu rotation
// `tilt` about the object origin and translated in the image plane by (tx, ty).
inline Pose<double> camera_pose(double depth, const Eigen::Vector3d& tilt = Eigen::Vector3d::Zero(), double tx = 0.0,
                                double ty = 0.0) {
  Pose<double> cMo = Pose<double>::Identity();
  cMo.linear() = rotation_exp(tilt);
  cMo.translation() = Eigen::Vector3d(tx, ty, depth);
  return cMo;
}

inline std::vector<Eigen::Vector2d> complex_shape() { return sim::complex_shape(); }

inline std::vector<Eigen::Vector2d> rectangle(double half_width, double half_height) {
  return {{-half_width, -half_height}, {half_width, -half_height}, {half_width, half_height}, {-half_width, half_height}};
}

inline std::vector<Eigen::Vector2d> triangle() { return {{-0.06, -0.04}, {0.08, -0.03}, {-0.01, 0.07}}; }

// A random star-shaped (hence simple) polygon around the origin.
inline std::vector<Eigen::Vector2d> random_polygon(std::mt19937& rng, int vertices, double radius) {
  std::uniform_real_distribution<double> r(0.4 * radius, radius);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  std::vector<Eigen::Vector2d> poly;
  for (int k = 0; k < vertices; ++k) {
    const double angle = 2.0 * M_PI * (k + 0.5 + jitter(rng)) / vertices;
    const double rho = r(rng);
    poly.emplace_back(rho * std::cos(angle), rho * std::sin(angle));
  }
  return poly;
}

// Random points in a box, non-symmetric by construction.
inline std::vector<Eigen::Vector2d> random_points(std::mt19937& rng, int count, double half_size) {
  std::uniform_real_distribution<double> u(-half_size, half_size);
  std::vector<Eigen::Vector2d> pts;
  for (int k = 0; k < count; ++k) pts.emplace_back(u(rng), 0.6 * u(rng) + 0.2 * half_size);
  return pts;
}

inline Twist<double> unit_twist(int axis) {
  Twist<double> xi = Twist<double>::Zero();
  xi(axis) = 1.0;
  return xi;
}

}  // namespace vservo::test
