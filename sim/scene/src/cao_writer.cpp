#include "vservo/sim/scene/cao_writer.hpp"

#include <iomanip>
#include <sstream>

namespace vservo::sim::scene {

std::string to_cao(const ObjectModel& model) {
  std::ostringstream out;
  out << std::setprecision(9);
  out << "V1\n";
  out << "# " << model.name << ": object frame, metres; written by vservo's sim/scene\n";
  out << "# 3D points\n" << model.points.size() << "\n";
  for (const auto& p : model.points) out << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  out << "# 3D lines\n0\n";
  out << "# Faces from 3D lines\n0\n";
  out << "# Faces from 3D points (counter-clockwise seen from outside)\n" << model.faces.size() << "\n";
  for (const auto& f : model.faces) {
    out << f.points.size();
    for (int i : f.points) out << ' ' << i;
    out << '\n';
  }
  out << "# 3D cylinders: axis point, axis point, radius\n" << model.cylinders.size() << "\n";
  for (const auto& c : model.cylinders) out << c.axis_first << ' ' << c.axis_second << ' ' << c.radius << '\n';
  out << "# 3D circles: radius, centre, two points of the circle's plane\n" << model.circles.size() << "\n";
  for (const auto& c : model.circles) {
    out << c.radius << ' ' << c.centre << ' ' << c.on_plane_first << ' ' << c.on_plane_second << '\n';
  }
  return out.str();
}

}  // namespace vservo::sim::scene
