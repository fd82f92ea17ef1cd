// The three objects of the tracker's synthetic sequences: a box, a non-convex L-shaped
// block whose own parts hide some of its edges, and a box carrying a cylinder.
#pragma once

#include <optional>
#include <string>

#include "vservo/sim/scene/object_model.hpp"

namespace vservo::sim::scene {

enum class SceneObject { box, nonconvex, box_cylinder };

std::optional<SceneObject> parse_scene_object(const std::string& name);
std::string scene_object_name(SceneObject object);

// A 0.10 × 0.08 × 0.06 m box, frame at its centre, x along the longest side, z along the shortest.
ObjectModel box_model();
// An L-shaped block 0.10 × 0.06 × 0.07 m (x, y, z): a 0.05 × 0.035 m notch removed from the top.
ObjectModel nonconvex_model();
// A 0.10 × 0.08 × 0.04 m box with a cylinder of radius 0.02 m and height 0.05 m standing on its top
// face; the cylinder's top cap is also a model circle.
ObjectModel box_cylinder_model();

ObjectModel object_model(SceneObject object);

}  // namespace vservo::sim::scene
