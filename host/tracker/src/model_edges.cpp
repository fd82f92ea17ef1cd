#include "vservo/tracker/model_edges.hpp"

#include <algorithm>
#include <map>
#include <utility>

#include <Eigen/Geometry>

namespace vservo::tracker {
namespace {

using EdgeKey = std::pair<int, int>;

EdgeKey key_of(int a, int b) { return a < b ? EdgeKey{a, b} : EdgeKey{b, a}; }

// Newell's method: the normal of a (nearly) planar loop as the sum of the cross products of its
// consecutive vertices; its norm is twice the area.
Eigen::Vector3d newell_normal(const std::vector<Eigen::Vector3d>& loop) {
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < loop.size(); ++i) n += loop[i].cross(loop[(i + 1) % loop.size()]);
  return n;
}

int add_edge(std::map<EdgeKey, int>& index, ModelGeometry& geometry, const CaoModel& model, int a, int b) {
  const EdgeKey key = key_of(a, b);
  const auto found = index.find(key);
  if (found != index.end()) return found->second;
  ModelEdge edge;
  edge.first = model.points[static_cast<std::size_t>(a)];
  edge.second = model.points[static_cast<std::size_t>(b)];
  geometry.edges.push_back(edge);
  const int id = static_cast<int>(geometry.edges.size()) - 1;
  index.emplace(key, id);
  return id;
}

}  // namespace

ModelGeometry build_model_geometry(const CaoModel& model) {
  ModelGeometry geometry;
  std::map<EdgeKey, int> index;
  for (const CaoLine& line : model.lines) {
    if (line.first != line.second) add_edge(index, geometry, model, line.first, line.second);
  }
  for (const CaoFace& face : model.faces) {
    ModelFace f;
    for (int p : face.points) f.vertices.push_back(model.points[static_cast<std::size_t>(p)]);
    const Eigen::Vector3d n = newell_normal(f.vertices);
    const bool usable = f.vertices.size() >= 3 && n.norm() > 1e-12;
    int face_id = -1;
    if (usable) {
      f.normal = n.normalized();
      for (const auto& v : f.vertices) f.centroid += v;
      f.centroid /= static_cast<double>(f.vertices.size());
      geometry.faces.push_back(f);
      face_id = static_cast<int>(geometry.faces.size()) - 1;
    }
    const std::size_t count = face.points.size();
    for (std::size_t i = 0; count >= 2 && i < count; ++i) {
      const int a = face.points[i];
      const int b = face.points[(i + 1) % count];
      if (a == b || (count == 2 && i == 1)) continue;
      const int edge = add_edge(index, geometry, model, a, b);
      auto& faces = geometry.edges[static_cast<std::size_t>(edge)].faces;
      if (face_id >= 0 && std::find(faces.begin(), faces.end(), face_id) == faces.end()) faces.push_back(face_id);
    }
  }
  return geometry;
}

}  // namespace vservo::tracker
