// Writes an ObjectModel as a ViSP .cao model, version V1: the header, then every section with its
// count — 3D points, 3D lines, faces from 3D lines, faces from 3D points (`n p0 p1 …`),
// 3D cylinders (`i j radius`), 3D circles (`radius centre p1 p2`). Comments sit on lines of their
// own starting with '#', since ViSP's reader only skips those.
#pragma once

#include <string>

#include "vservo/sim/scene/object_model.hpp"

namespace vservo::sim::scene {

std::string to_cao(const ObjectModel& model);

}  // namespace vservo::sim::scene
