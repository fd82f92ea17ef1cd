// What the surfaces of an ObjectModel look like: one texture per face, per cylinder side and per
// cylinder cap, drawn at random (base grey level, pattern, tints) from a seed.
#pragma once

#include <cstdint>
#include <vector>

#include "vservo/sim/scene/object_model.hpp"
#include "vservo/sim/scene/texture.hpp"

namespace vservo::sim::scene {

struct CylinderAppearance {
  Texture side;   // s = arc length from the reference generator, t = height along the axis
  Texture first_cap;
  Texture second_cap;
};

struct ModelAppearance {
  std::vector<Texture> faces;  // one per ObjectModel::faces
  std::vector<CylinderAppearance> cylinders;
};

ModelAppearance random_appearance(const ObjectModel& model, std::uint64_t seed);
// Richly textured, low-contrast edges: every surface smooth noise of 5–8 mm cells and 45–60 grey
// levels of amplitude about one base grey level (±4 from surface to surface), so that the texture
// has strong corners everywhere and the object's own edges are hardly steps at all.
ModelAppearance rich_texture_appearance(const ObjectModel& model, std::uint64_t seed);
// Every surface the same uniform grey level (for tests of geometry).
ModelAppearance uniform_appearance(const ObjectModel& model, float grey);

}  // namespace vservo::sim::scene
