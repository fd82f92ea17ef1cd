// A measurement turns a frame into what the controller servoes on (docs/architecture.md, "Host data
// flow"): dense moments of the binarised image, discrete moments of tracked points, or the pose of
// a known 3D model. The run loop and the controller link see only this interface.
#pragma once

#include <string>

#include "vservo/measurement/observation.hpp"
#include "vservo/source/frame.hpp"

namespace vservo::measurement {

class Measurement {
 public:
  virtual ~Measurement() = default;
  Measurement() = default;
  Measurement(const Measurement&) = delete;
  Measurement& operator=(const Measurement&) = delete;

  // One frame's observation; an invalid one when the object is not found in it. A measurement that
  // tracks (points, a pose) starts from its previous frame.
  virtual Observation measure(const source::Frame& frame) = 0;
  virtual ObservationKind kind() const = 0;
  virtual std::string description() const = 0;
};

}  // namespace vservo::measurement
