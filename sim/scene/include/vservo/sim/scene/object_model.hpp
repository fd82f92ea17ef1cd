// A rigid 3D object as the tracker's model knows it, in its own frame (metres): planar faces given
// as vertex loops, counter-clockwise seen from outside (outward normal by the right-hand rule, the
// .cao convention), cylinders given by their axis end points and radius, and circles (used only by
// the model file: the cylinder's visible cap). The renderer draws exactly this geometry.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace vservo::sim::scene {

struct ModelFace {
  std::vector<int> points;  // indices into ObjectModel::points, ≥ 3, planar, simple polygon
};

// A solid cylinder whose axis runs from points[axis_first] to points[axis_second], closed by two
// flat caps.
struct ModelCylinder {
  int axis_first = 0;
  int axis_second = 0;
  double radius = 0.0;
};

// A circle of `radius` centred on points[centre], in the plane through centre, on_plane_first and
// on_plane_second (the order of ViSP's "3D circles" lines: radius, centre, two points of the plane).
struct ModelCircle {
  double radius = 0.0;
  int centre = 0;
  int on_plane_first = 0;
  int on_plane_second = 0;
};

struct ObjectModel {
  std::string name;
  std::vector<Eigen::Vector3d> points;
  std::vector<ModelFace> faces;
  std::vector<ModelCylinder> cylinders;
  std::vector<ModelCircle> circles;
};

// Outward unit normal of a face by Newell's method (robust for non-convex planar loops).
Eigen::Vector3d face_normal(const ObjectModel& model, const ModelFace& face);

// Adds the prism of a 2D profile (counter-clockwise in the (a, b) coordinates) swept along
// ea × eb from height h0 to h1, with outward-oriented faces: a cap at each end and one side per
// profile edge. X = a ea + b eb + h (ea × eb) + origin.
void add_prism(ObjectModel& model, const std::vector<Eigen::Vector2d>& profile, const Eigen::Vector3d& origin,
               const Eigen::Vector3d& ea, const Eigen::Vector3d& eb, double h0, double h1);

}  // namespace vservo::sim::scene
