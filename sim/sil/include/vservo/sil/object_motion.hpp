// Where a scenario's object is in the world at time t (paper §3: "an object moved by hand while the
// servo keeps the camera rigidly linked to it"): still, carried by a conveyor at a constant
// velocity, or carried by hand — a smooth periodic motion in translation (in the arm's base frame)
// and in rotation (about the object's own axes), ramped in by (1 − cos)/2 over its first period so
// that position, velocity and acceleration start from rest.
#pragma once

#include "vservo/common/se3.hpp"
#include "vservo/sil/scenario.hpp"

namespace vservo::sil {

class ObjectMotion {
 public:
  // `start_time_s`: when the motion begins (the scenario's from_iteration, in seconds).
  ObjectMotion(const ObjectMotionSpec& spec, double start_time_s);

  // bMo(t) from bMo(0) = `base_M_object`.
  Pose<double> base_M_object(const Pose<double>& base_M_object, double t) const;

 private:
  ObjectMotionSpec spec_;
  double start_s_;
};

}  // namespace vservo::sil
