// Test scenes for the tracker: a box model built in code (the .cao loader is tested on its own)
// and an anti-aliased rendering of it — each face a flat grey, drawn back to front, over a smooth
// background — so that the tracker's tests know the exact pose of every image.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "vservo/common/se3.hpp"
#include "vservo/host/camera_intrinsics.hpp"
#include "vservo/tracker/cao_model.hpp"

namespace vservo::test {

// Box of sides sx, sy, sz centred on the origin; faces counter-clockwise seen from outside.
inline tracker::CaoModel box_model(double sx, double sy, double sz) {
  tracker::CaoModel m;
  const double x = sx / 2, y = sy / 2, z = sz / 2;
  m.points = {{-x, -y, -z}, {x, -y, -z}, {x, y, -z}, {-x, y, -z}, {-x, -y, z}, {x, -y, z}, {x, y, z}, {-x, y, z}};
  const std::vector<std::vector<int>> loops = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                               {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}};
  for (const auto& loop : loops) m.faces.push_back({loop, {}, ""});
  return m;
}

inline CameraIntrinsics test_camera() {
  CameraIntrinsics c;
  c.px = c.py = 600.0;
  c.u0 = 319.5;
  c.v0 = 239.5;
  c.width = 640;
  c.height = 480;
  return c;
}

// Object pose from translation and θu.
inline Pose<double> make_pose(double tx, double ty, double tz, double rx, double ry, double rz) {
  Pose<double> p = Pose<double>::Identity();
  p.linear() = rotation_exp(Eigen::Vector3d(rx, ry, rz));
  p.translation() = Eigen::Vector3d(tx, ty, tz);
  return p;
}

// Renders the model's front faces (painter's algorithm, exact for convex objects), grey levels
// cycling through `greys`, with `gain` scaling every intensity (a lighting change). Edges are
// anti-aliased by 4× supersampling and area averaging (OpenCV's LINE_AA fill widens polygons by
// about half a pixel, a bias the tracker would faithfully measure): low-resolution pixel u covers
// [u − ½, u + ½], i.e. high-resolution coordinate 4u + 1.5 at its centre.
inline cv::Mat render_model(const tracker::CaoModel& model, const Pose<double>& cMo, const CameraIntrinsics& camera,
                            double gain = 1.0) {
  constexpr int kSuper = 4;
  cv::Mat image(camera.height * kSuper, camera.width * kSuper, CV_8UC1);
  for (int v = 0; v < image.rows; ++v) {
    for (int u = 0; u < image.cols; ++u) {
      image.at<unsigned char>(v, u) = cv::saturate_cast<unsigned char>(gain * (40.0 + 30.0 * u / image.cols + 20.0 * v / image.rows));
    }
  }
  static const double greys[] = {200.0, 150.0, 110.0, 230.0, 175.0, 130.0};
  struct Face {
    double depth;
    std::vector<cv::Point> polygon;
    double grey;
  };
  std::vector<Face> faces;
  for (std::size_t f = 0; f < model.faces.size(); ++f) {
    std::vector<Eigen::Vector3d> c;
    for (int i : model.faces[f].points) c.push_back(cMo * model.points[static_cast<std::size_t>(i)]);
    Eigen::Vector3d n = Eigen::Vector3d::Zero(), centre = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < c.size(); ++i) {
      n += c[i].cross(c[(i + 1) % c.size()]);
      centre += c[i];
    }
    centre /= static_cast<double>(c.size());
    if (n.dot(centre) >= 0.0) continue;  // back face
    Face face{centre.norm(), {}, greys[f % 6]};
    for (const auto& p : c) {
      const double u = kSuper * (camera.u0 + camera.px * p.x() / p.z()) + 0.5 * (kSuper - 1);
      const double v = kSuper * (camera.v0 + camera.py * p.y() / p.z()) + 0.5 * (kSuper - 1);
      face.polygon.emplace_back(static_cast<int>(std::lround(16.0 * u)), static_cast<int>(std::lround(16.0 * v)));
    }
    faces.push_back(face);
  }
  std::sort(faces.begin(), faces.end(), [](const Face& a, const Face& b) { return a.depth > b.depth; });
  for (const Face& face : faces) {
    const std::vector<std::vector<cv::Point>> polygons = {face.polygon};
    cv::fillPoly(image, polygons, cv::Scalar(gain * face.grey), cv::LINE_8, 4);
  }
  cv::Mat low;
  cv::resize(image, low, cv::Size(camera.width, camera.height), 0, 0, cv::INTER_AREA);
  return low;
}

// Rotation angle (radians) and translation distance (metres) between two poses.
inline double rotation_error(const Pose<double>& a, const Pose<double>& b) {
  return theta_u(Eigen::Matrix3d(a.linear().transpose() * b.linear())).norm();
}
inline double translation_error(const Pose<double>& a, const Pose<double>& b) {
  return (a.translation() - b.translation()).norm();
}

}  // namespace vservo::test
