// What a measurement makes of one frame, as the controller link sends it: the object's image
// moments (paper §2) or its pose from the model-based tracker (paper §3).
#pragma once

#include <cstdint>

#include "vservo/common/moment_set.hpp"
#include "vservo/common/se3.hpp"

namespace vservo::measurement {

enum class ObservationKind : std::uint8_t { moments, pose };

struct Observation {
  ObservationKind kind = ObservationKind::moments;
  // The object was measured: moments of the whole object (any pixel of it, or every point of the
  // desired set), or a pose the tracker graded good. Invalid means "tracking lost" on the bus.
  bool valid = false;
  MomentSet<double> moments{};  // kind moments: normalised coordinates of the measurement's camera
  int threshold = 0;            // dense moments: the binarisation threshold used (the graded low level)
  Pose<double> cMo = Pose<double>::Identity();  // kind pose
  double inlier_ratio = 0.0;                    // kind pose: of the tracker's sites
  double residual_px = 0.0;
  int sites = 0;
};

}  // namespace vservo::measurement
