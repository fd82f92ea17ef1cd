// The pose of a known 3D object (a .cao model) from the model-based edge tracker (paper §3,
// host/tracker): each frame is tracked from the previous pose, starting at the initial pose an
// operator gives (the paper's manual initialisation). A frame the tracker grades lost gives an
// invalid observation; the tracker starts the next frame again from its last good pose.
#pragma once

#include <memory>

#include "vservo/measurement/measurement.hpp"
#include "vservo/tracker/edge_tracker.hpp"

namespace vservo::measurement {

class ModelPoseMeasurement final : public Measurement {
 public:
  // Throws tracker::TrackerParameterError for invalid parameters.
  ModelPoseMeasurement(const tracker::CaoModel& model, const CameraIntrinsics& camera,
                       const tracker::TrackerParameters& parameters, const Pose<double>& initial_cMo);

  Observation measure(const source::Frame& frame) override;
  ObservationKind kind() const override { return ObservationKind::pose; }
  std::string description() const override { return "pose of a .cao model (edge tracker)"; }

  const tracker::EdgeTracker& tracker() const { return *tracker_; }
  const tracker::FrameQuality& last_quality() const { return quality_; }

 private:
  std::unique_ptr<tracker::EdgeTracker> tracker_;
  tracker::FrameQuality quality_;
};

}  // namespace vservo::measurement
