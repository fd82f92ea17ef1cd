// Global lighting of a frame: I' = gain · (1 + gradient · r(u, v)) · I + offset, where r is the
// signed distance from the image centre along the gradient direction, in half image widths — a
// gain and offset change of the whole image plus an illumination ramp whose direction turns.
#pragma once

#include <opencv2/core.hpp>

namespace vservo::sim::scene {

struct Lighting {
  double gain = 1.0;
  double offset = 0.0;      // grey levels
  double gradient = 0.0;    // relative gain change per half image width
  double direction = 0.0;   // radians, of the ramp in the image (0: brighter to the right)

  bool is_neutral() const { return gain == 1.0 && offset == 0.0 && gradient == 0.0; }
};

// The lighting of the change phase at progress p ∈ [0, 1] (neutral at both ends, smooth in p):
// the gain dips by 35 %, the offset rises by up to 25 grey levels, a ±40 % ramp turns once.
Lighting lighting_change(double p);

void apply_lighting(cv::Mat1f& image, const Lighting& lighting);

}  // namespace vservo::sim::scene
