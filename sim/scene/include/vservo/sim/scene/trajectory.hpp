// The object's motion in a sequence: cMo at time t (seconds; a 30 Hz camera takes frame k at
// t = k/30). The object turns about its own vertical axis through ±1 rad so side faces appear and
// disappear, nods (the viewing elevation swings between ~18° and ~42°), drifts sideways by a few
// centimetres and in depth between 0.40 and 0.54 m, all as slow sums of sines: at 30 Hz no model
// point moves more than ~3 px between frames.
#pragma once

#include "vservo/common/se3.hpp"
#include "vservo/sim/scene/object_catalogue.hpp"

namespace vservo::sim::scene {

constexpr double kFrameRate = 30.0;  // Hz

Pose<double> object_trajectory(SceneObject object, double t);

}  // namespace vservo::sim::scene
