// The tracker's view of a sim/scene sequence: its model as the tracker loads it (through the .cao
// text) and its camera as CameraIntrinsics.
#pragma once

#include <stdexcept>

#include "vservo/host/camera_intrinsics.hpp"
#include "vservo/sim/scene/cao_writer.hpp"
#include "vservo/sim/scene/sequence_generator.hpp"
#include "vservo/tracker/cao_model.hpp"

namespace vservo::test {

inline tracker::CaoModel scene_model(const sim::scene::SequenceGenerator& generator) {
  const tracker::CaoLoadResult loaded = tracker::load_cao(sim::scene::to_cao(generator.model()));
  if (!loaded.model) throw std::runtime_error("the scene's model does not load: " + describe(loaded.error));
  return *loaded.model;
}

inline CameraIntrinsics scene_camera(const sim::scene::SequenceGenerator& generator) {
  CameraIntrinsics camera;
  camera.px = generator.camera().px;
  camera.py = generator.camera().py;
  camera.u0 = generator.camera().u0;
  camera.v0 = generator.camera().v0;
  camera.width = generator.camera().width;
  camera.height = generator.camera().height;
  return camera;
}

}  // namespace vservo::test
