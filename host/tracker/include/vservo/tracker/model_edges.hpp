// The tracked geometry of a .cao model: its faces with their outward normals and the set of its
// straight edges (the explicit 3D lines and every side of every face, each once), each edge knowing
// the faces it borders, which visibility needs.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "vservo/tracker/cao_model.hpp"

namespace vservo::tracker {

struct ModelFace {
  std::vector<Eigen::Vector3d> vertices;  // object frame, in loop order
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // outward (right-hand rule of the loop), unit
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
};

struct ModelEdge {
  Eigen::Vector3d first = Eigen::Vector3d::Zero();   // object frame
  Eigen::Vector3d second = Eigen::Vector3d::Zero();
  std::vector<int> faces;  // indices of the faces this edge is a side of (empty: a free line)
};

struct ModelGeometry {
  std::vector<ModelFace> faces;
  std::vector<ModelEdge> edges;
};

// Faces with fewer than 3 points or a zero area are kept out of visibility (they cannot occlude
// and have no normal); their sides are still edges.
ModelGeometry build_model_geometry(const CaoModel& model);

}  // namespace vservo::tracker
