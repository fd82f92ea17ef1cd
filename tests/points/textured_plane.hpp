// The scene of the point tests: a textured plate (sim/planar's random blobs or checkerboard) seen
// by the planar renderer's 640 × 480 camera, with the exact image of any point of the plate as the
// ground truth (a planar point projects by the camera model, no sampling involved).
#pragma once

#include <cmath>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "vservo/common/se3.hpp"
#include "vservo/sim/planar/planar_renderer.hpp"
#include "vservo/sim/planar/planar_scene.hpp"
#include "vservo/sim/planar/planar_texture.hpp"

namespace vservo::test {

// 0.30 m × 0.225 m of random blobs, 160 × 120 texels of 1.9 mm: at 0.5 m (600 px focal) a texel is
// 2.25 px, so the texture is magnified, never aliased, and its image well sampled (the bilinear
// texture has little energy near the pixel grid's Nyquist frequency, which biases sub-pixel
// trackers that interpolate the image bilinearly).
inline sim::PlanarScene textured_plate_scene(double noise_sigma = 0.0, std::uint64_t seed = 7) {
  sim::PlanarScene scene;
  scene.object = sim::textured_rectangle_object(sim::random_blob_texture(160, 120, 0.3 / 160, seed));
  scene.background = 30.0;
  scene.noise_sigma = noise_sigma;
  return scene;
}

// Camera on the plate's normal at `distance`, looking at its centre (cMo: object → camera).
inline Pose<double> facing_pose(double distance) {
  Pose<double> cMo = Pose<double>::Identity();
  cMo.translation() = Eigen::Vector3d(0.0, 0.0, distance);
  return cMo;
}

inline Pose<double> pose_of(const Eigen::Vector3d& theta_u, const Eigen::Vector3d& translation) {
  Pose<double> cMo = Pose<double>::Identity();
  cMo.linear() = rotation_exp(theta_u);
  cMo.translation() = translation;
  return cMo;
}

// The point of the plate (object frame, z = 0) that pixel (u, v) shows from pose cMo.
inline Eigen::Vector2d plate_point(const sim::SimCamera& camera, const Pose<double>& cMo, const cv::Point2f& pixel) {
  const Eigen::Vector3d ray = camera.ray(pixel.x, pixel.y);
  const Eigen::Vector3d normal = cMo.linear().col(2);
  const double depth = normal.dot(cMo.translation()) / normal.dot(ray);
  return (cMo.inverse() * (depth * ray)).head<2>();
}

inline cv::Point2f project(const sim::SimCamera& camera, const Pose<double>& cMo, const Eigen::Vector2d& point) {
  const Eigen::Vector2d uv = camera.project(cMo * Eigen::Vector3d(point.x(), point.y(), 0.0));
  return {static_cast<float>(uv.x()), static_cast<float>(uv.y())};
}

inline double distance(const cv::Point2f& a, const cv::Point2f& b) { return std::hypot(a.x - b.x, a.y - b.y); }

}  // namespace vservo::test
