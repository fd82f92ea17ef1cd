// The three objects and their .cao text: closed, outward-oriented solids of the stated size.
#include <catch2/catch.hpp>

#include <map>
#include <sstream>
#include <string>
#include <utility>

#include "vservo/sim/scene/cao_writer.hpp"
#include "vservo/sim/scene/object_catalogue.hpp"

using namespace vservo::sim::scene;

namespace {

// Signed volume by the divergence theorem over fan triangles: V = 1/6 Σ p0 · (pi × pi+1); positive
// iff the faces are oriented outward.
double signed_volume(const ObjectModel& m) {
  double v = 0.0;
  for (const auto& f : m.faces) {
    const Eigen::Vector3d& p0 = m.points[static_cast<std::size_t>(f.points[0])];
    for (std::size_t i = 1; i + 1 < f.points.size(); ++i) {
      v += p0.dot(
          m.points[static_cast<std::size_t>(f.points[i])].cross(m.points[static_cast<std::size_t>(f.points[i + 1])]));
    }
  }
  return v / 6.0;
}

// A closed, consistently oriented surface uses every directed edge exactly once and its reverse too.
bool closed_and_consistent(const ObjectModel& m) {
  std::map<std::pair<int, int>, int> directed;
  for (const auto& f : m.faces) {
    for (std::size_t i = 0; i < f.points.size(); ++i) ++directed[{f.points[i], f.points[(i + 1) % f.points.size()]}];
  }
  for (const auto& [edge, count] : directed) {
    if (count != 1 || directed.count({edge.second, edge.first}) != 1) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("object_models_are_closed_outward_solids_of_their_size") {
  const ObjectModel box = box_model(), l_block = nonconvex_model(), with_cylinder = box_cylinder_model();
  for (const ObjectModel* m : {&box, &l_block, &with_cylinder}) {
    INFO(m->name);
    CHECK(closed_and_consistent(*m));
  }
  CHECK(signed_volume(box) == Approx(0.10 * 0.08 * 0.06));
  CHECK(signed_volume(l_block) == Approx(0.10 * 0.07 * 0.06 - 0.05 * 0.035 * 0.06));
  CHECK(signed_volume(with_cylinder) == Approx(0.10 * 0.08 * 0.04));
  CHECK(box.faces.size() == 6);
  CHECK(l_block.faces.size() == 8);
  REQUIRE(with_cylinder.cylinders.size() == 1);
  REQUIRE(with_cylinder.circles.size() == 1);
}

TEST_CASE("object_names_parse_back") {
  for (SceneObject o : {SceneObject::box, SceneObject::nonconvex, SceneObject::box_cylinder}) {
    CHECK(parse_scene_object(scene_object_name(o)) == o);
  }
  CHECK_FALSE(parse_scene_object("sphere").has_value());
}

TEST_CASE("cylinder_cap_circle_lies_on_the_cylinder_top") {
  const ObjectModel m = box_cylinder_model();
  const ModelCylinder& c = m.cylinders[0];
  const ModelCircle& k = m.circles[0];
  CHECK(k.centre == c.axis_second);
  CHECK(k.radius == c.radius);
  const Eigen::Vector3d axis =
      m.points[static_cast<std::size_t>(c.axis_second)] - m.points[static_cast<std::size_t>(c.axis_first)];
  for (int p : {k.on_plane_first, k.on_plane_second}) {
    const Eigen::Vector3d d = m.points[static_cast<std::size_t>(p)] - m.points[static_cast<std::size_t>(k.centre)];
    CHECK(std::abs(d.dot(axis)) < 1e-12);  // in the cap's plane
  }
}

TEST_CASE("to_cao_writes_every_section_with_its_count") {
  const ObjectModel m = box_cylinder_model();
  std::istringstream in(to_cao(m));
  std::string line;
  std::vector<std::string> data;  // lines that are not comments
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] != '#') data.push_back(line);
  }
  REQUIRE(data.size() > 3);
  CHECK(data[0] == "V1");
  std::size_t at = 1;
  const std::size_t counts[] = {m.points.size(), 0, 0, m.faces.size(), m.cylinders.size(), m.circles.size()};
  for (std::size_t count : counts) {
    REQUIRE(at < data.size());
    CHECK(std::stoul(data[at]) == count);
    at += 1 + count;
  }
  CHECK(at == data.size());
  // A face line is its vertex count followed by the indices.
  CHECK(data[1 + 1 + m.points.size() + 1 + 1 + 1] == "4 3 2 1 0");
}
