#include "vservo/runner/run_loop.hpp"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <stdexcept>

namespace vservo::runner {

namespace {

using protocol::SupervisorState;

double realtime_s() {
  timespec t{};
  clock_gettime(CLOCK_REALTIME, &t);
  return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
}

double rotation_angle(const Pose<double>& pose) { return theta_u(Eigen::Matrix3d(pose.linear())).norm(); }

// The stop reason of a fault, with what to change where the fault is the settings' (a controller
// computing in fixed point has the decoupled moment law only).
std::string fault_reason(protocol::FaultCode fault) {
  std::string reason = std::string("fault: ") + protocol::to_string(fault);
  if (fault == protocol::FaultCode::law_not_offered) {
    reason += " (this controller has no plane-pose law: set controller.moment_law: decoupled)";
  }
  return reason;
}

}  // namespace

RunLoop::RunLoop(source::ImageSource& source, measurement::Measurement& measurement, ControllerConnection& controller,
                 const RunLoopSettings& settings)
    : source_(&source), measurement_(&measurement), controller_(&controller), settings_(settings) {}

bool RunLoop::acquire(source::Frame& frame, IterationRecord& r) {
  r.iteration = iteration_;
  r.time_s = iteration_ * settings_.period_s;
  if (!source_->next(frame)) {
    stop("end of " + source_->description());
    return false;
  }
  r.image_time_s = realtime_s();  // the image is ready once the source has delivered (or rendered) it
  if (frame.true_cMo) {
    r.truth_known = true;
    r.cMo = *frame.true_cMo;
    if (settings_.desired_cMo) {
      const Pose<double> cdMc = *settings_.desired_cMo * r.cMo.inverse();
      r.translation_error_m = cdMc.translation().norm();
      r.rotation_error_rad = rotation_angle(cdMc);
    }
  }
  return true;
}

void RunLoop::send(const measurement::Observation& o, int images, double measure_ms) {
  ControllerLink& link = controller_->link();
  bool sent = false;
  if (o.valid) {
    const LinkStatus status = o.kind == measurement::ObservationKind::pose
                                  ? link.pose(o.cMo, o.inlier_ratio, o.residual_px, o.sites)
                                  : link.moments(o.moments);
    sent = status.ok();
  }
  // The status frame ends every image (the lockstep controller steps on it): lost when nothing
  // usable went out.
  (void)link.tracking(sent ? protocol::TrackingState::tracking : protocol::TrackingState::lost, images, measure_ms);
}

bool RunLoop::step() {
  if (finished_) return false;
  if (!controller_->before_image()) {
    stop("stop signal");
    return false;
  }
  IterationRecord r;
  source::Frame frame;
  if (!acquire(frame, r)) return false;
  controller_->note_image(r);

  const auto start = std::chrono::steady_clock::now();
  const measurement::Observation o = measurement_->measure(frame);
  r.measure_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  r.visible_fraction = frame.visible_fraction ? *frame.visible_fraction : (o.valid ? 1.0 : 0.0);
  r.threshold = o.threshold;
  r.measured = o.valid;
  r.sites = o.sites;
  r.inlier_ratio = o.inlier_ratio;
  r.residual_px = o.residual_px;
  send(o, iteration_ + 1, r.measure_ms);
  if (!controller_->after_image()) {
    stop(controller_->stop_reason());
    return false;
  }
  controller_->note_step(r);
  records_.push_back(r);
  if (first_image_.empty()) first_image_ = frame.image;
  last_image_ = frame.image;
  if (observer_) observer_(frame, o, r);
  ++iteration_;
  finish(r);
  return !finished_;
}

void RunLoop::finish(const IterationRecord& r) {
  if (r.state == SupervisorState::converged && converged_at_ < 0) converged_at_ = r.iteration;
  if (r.state == SupervisorState::fault) {
    stop(fault_reason(r.fault));
  } else if (converged_at_ >= 0 && settings_.run.stop_when_converged &&
             iteration_ > converged_at_ + settings_.run.extra_iterations) {
    stop("converged");
  } else if (iteration_ >= settings_.run.max_iterations) {
    stop("iteration limit");
  }
}

void RunLoop::stop(const std::string& reason) {
  finished_ = true;
  stop_reason_ = reason;
}

void RunLoop::run(const std::function<void(const IterationRecord&)>& progress) {
  while (!finished_) {
    const std::size_t before = records_.size();
    step();
    if (progress && records_.size() > before) progress(records_.back());
  }
  controller_->finish();
}

RunSummary RunLoop::summary(const std::string& name) const {
  RunSummary s;
  s.scenario = name;
  summarise_records(records_, s);
  s.converged_at = converged_at_;
  s.converged = converged_at_ >= 0 && !records_.empty() && records_.back().state == SupervisorState::converged;
  s.stop_reason = finished_ ? stop_reason_ : "running";
  return s;
}

TaughtReference teach_desired(measurement::Measurement& measurement, source::ImageSource& desired_images, int frames) {
  TaughtReference taught;
  measurement::Observation& mean = taught.observation;
  for (int j = 0; j < frames; ++j) {
    source::Frame frame;
    if (!desired_images.next(frame)) throw std::runtime_error("no desired image from " + desired_images.description());
    const measurement::Observation o = measurement.measure(frame);
    if (!o.valid) throw std::runtime_error("the object is not found in the desired image");
    if (frame.visible_fraction) {
      taught.min_visible_fraction = std::min(taught.min_visible_fraction.value_or(1.0), *frame.visible_fraction);
    }
    if (j == 0) {
      mean = o;
      taught.image = frame.image;
      continue;
    }
    if (o.kind == measurement::ObservationKind::pose) {
      mean = o;  // a pose is not averaged: the last one's
      continue;
    }
    for (std::size_t k = 0; k < mean.moments.m.size(); ++k) mean.moments.m[k] += o.moments.m[k];
  }
  if (mean.kind == measurement::ObservationKind::moments) {
    for (double& m : mean.moments.m) m /= frames;
  }
  return taught;
}

}  // namespace vservo::runner
