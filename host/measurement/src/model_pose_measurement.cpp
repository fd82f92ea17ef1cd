#include "vservo/measurement/model_pose_measurement.hpp"

namespace vservo::measurement {

ModelPoseMeasurement::ModelPoseMeasurement(const tracker::CaoModel& model, const CameraIntrinsics& camera,
                                           const tracker::TrackerParameters& parameters,
                                           const Pose<double>& initial_cMo)
    : tracker_(std::make_unique<tracker::EdgeTracker>(model, camera, parameters)) {
  tracker_->initialise(initial_cMo);
}

Observation ModelPoseMeasurement::measure(const source::Frame& frame) {
  Observation o;
  o.kind = ObservationKind::pose;
  if (frame.image.empty()) return o;
  quality_ = tracker_->track(frame.image);
  o.valid = quality_.status == tracker::TrackingStatus::ok;
  o.cMo = tracker_->pose();
  o.sites = quality_.sites;
  o.inlier_ratio = quality_.sites > 0 ? static_cast<double>(quality_.inliers) / quality_.sites : 0.0;
  o.residual_px = quality_.residual_px;
  return o;
}

}  // namespace vservo::measurement
