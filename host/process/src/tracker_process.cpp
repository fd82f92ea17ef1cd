#include "vservo/process/tracker_process.hpp"

#include <poll.h>

#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <opencv2/highgui.hpp>
#include <opencv2/imgcodecs.hpp>

#include "vservo/hal/stop_signal.hpp"
#include "vservo/host/camera_intrinsics.hpp"
#include "vservo/host/moment_overlay.hpp"
#include "vservo/sil/scenario_arm.hpp"
#include "vservo/sil/scenario_file.hpp"
#include "vservo/sil/scenario_settings.hpp"

namespace vservo::process {

namespace {

using protocol::CommandCode;
using protocol::SupervisorState;

constexpr double kDegree = M_PI / 180.0;
constexpr double kStartRetryS = 2.0;  // an enable that got no answer is sent again after this long

double monotonic_s() {
  timespec t{};
  clock_gettime(CLOCK_MONOTONIC, &t);
  return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
}

double realtime_s() {
  timespec t{};
  clock_gettime(CLOCK_REALTIME, &t);
  return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
}

void sleep_until_monotonic(double t_s) {
  timespec t{};
  t.tv_sec = static_cast<time_t>(t_s);
  t.tv_nsec = static_cast<long>((t_s - static_cast<double>(t.tv_sec)) * 1e9);
  (void)clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &t, nullptr);  // EINTR: the loop sees the stop signal
}

sil::Scenario load(const TrackerProcessOptions& o) {
  if (o.scenario.empty()) throw std::runtime_error("no scenario given (--scenario FILE)");
  sil::Scenario s = sil::load_scenario(o.scenario);
  if (!o.camera_model.empty()) s.tracker_camera = load_camera_intrinsics(o.camera_model);
  return s;
}

double rotation_angle(const Pose<double>& pose) { return theta_u(Eigen::Matrix3d(pose.linear())).norm(); }

// The principal axis of the centred second moments (paper eq. (20) before its orientation is
// resolved): enough for the picture.
double principal_axis(const MomentSet<double>& m) {
  const double m00 = m(0, 0);
  if (!(m00 > 0.0)) return 0.0;
  const double xg = m(1, 0) / m00;
  const double yg = m(0, 1) / m00;
  const double mu20 = m(2, 0) - m00 * xg * xg;
  const double mu02 = m(0, 2) - m00 * yg * yg;
  const double mu11 = m(1, 1) - m00 * xg * yg;
  return 0.5 * std::atan2(2.0 * mu11, mu20 - mu02);
}

}  // namespace

TrackerProcess::TrackerProcess(const TrackerProcessOptions& options)
    : options_(options),
      scenario_(load(options)),
      simulated_(scenario_),
      kinematics_(sil::scenario_arm(scenario_).parameters),
      max_iterations_(options_.max_iterations > 0 ? options_.max_iterations : scenario_.run.max_iterations) {
  if (options_.source == ImageSourceKind::simulated) {
    desired_ = simulated_.measure_desired(scenario_.desired_pose, scenario_.desired_frames);
    if (!desired_.visible || desired_.visible_fraction < 0.999) {
      throw std::runtime_error("the object is not entirely in the scenario's desired image");
    }
  } else {
    if (options_.desired_image.empty()) throw std::runtime_error("a real image source needs --desired-image FILE");
    const cv::Mat1b desired = cv::imread(options_.desired_image, cv::IMREAD_GRAYSCALE);
    if (desired.empty()) throw std::runtime_error(options_.desired_image + ": cannot read the desired image");
    desired_ = simulated_.measure_image(desired);
    if (!desired_.visible) throw std::runtime_error(options_.desired_image + ": no object in the desired image");
    video_ = std::make_unique<VideoSource>(options_.source, options_.source_path);
  }
  if (options_.display && std::getenv("DISPLAY") == nullptr) throw std::runtime_error("--display needs a DISPLAY");
  if (!bus_.open(options_.interface)) {
    throw std::runtime_error("cannot open CAN interface " + options_.interface + ": " + bus_.error());
  }
  link_ = std::make_unique<ControllerLink>(bus_);
}

TrackerProcess::~TrackerProcess() = default;

// Waits up to timeout_s for telemetry; returns true once more than `joint_positions_after`
// JointPosition samples have arrived (then also takes whatever else the step published).
bool TrackerProcess::wait_for_telemetry(int joint_positions_after, double timeout_s) {
  const double deadline = monotonic_s() + timeout_s;
  for (;;) {
    link_->poll();
    if (link_->telemetry().joint_positions > joint_positions_after) {
      link_->poll();
      return true;
    }
    const double left = deadline - monotonic_s();
    if (left <= 0.0 || hal::stop_requested()) return false;
    pollfd fd{bus_.native_handle(), POLLIN, 0};
    (void)::poll(&fd, 1, static_cast<int>(std::ceil(std::min(left, 0.05) * 1e3)));
  }
}

void TrackerProcess::start_controller() {
  const double deadline = monotonic_s() + options_.timeout_s;
  while (monotonic_s() < deadline && !hal::stop_requested()) {
    const sil::SettingsStatus settings =
        sil::send_scenario_settings(*link_, scenario_, desired_.moments, options_.watchdog_periods);
    if (!settings.ok()) {
      throw std::runtime_error(std::string("cannot send ") + settings.message + ": " + describe(settings.status));
    }
    const LinkStatus enable = link_->command(CommandCode::enable);
    if (!enable.ok()) throw std::runtime_error(std::string("cannot send enable: ") + describe(enable));
    const double retry = std::min(deadline, monotonic_s() + kStartRetryS);
    while (monotonic_s() < retry && !hal::stop_requested()) {
      wait_for_telemetry(link_->telemetry().joint_positions, retry - monotonic_s());
      const ControllerTelemetry& t = link_->telemetry();
      if (t.heartbeats > 0 && t.state == SupervisorState::servoing && t.joint_positions > 0) {
        log("controller on %s servoing (%s)", options_.interface.c_str(), options_.lockstep ? "lockstep" : "free-running");
        logged_state_ = t.state;
        return;
      }
      if (t.heartbeats > 0 && t.state == SupervisorState::fault) {
        throw std::runtime_error(std::string("the controller refused to start: ") + protocol::to_string(t.fault));
      }
    }
  }
  if (hal::stop_requested()) throw std::runtime_error("stopped by a signal while starting");
  throw std::runtime_error("no controller answered on " + options_.interface + " within " +
                           std::to_string(options_.timeout_s) + " s (is vs-controller running there?)");
}

bool TrackerProcess::acquire(int iteration, sil::IterationRecord& r, sil::Measurement& m) {
  r.iteration = iteration;
  r.time_s = iteration * scenario_.controller.period_ms * 1e-3;
  if (video_) {
    cv::Mat1b gray;
    if (!video_->next(gray)) {
      stop_reason_ = "end of " + video_->description();
      return false;
    }
    m = simulated_.measure_image(gray);
    r.visible_fraction = m.visible_fraction;
    r.threshold = m.threshold;
    return true;
  }
  const Eigen::Matrix<double, 6, 1> q = link_->telemetry().joint_position;
  const Pose<double> base_M_camera = kinematics_.base_M_camera(q);
  if (!object_placed_) {
    // As in the SIL loop: the object is where the initial pose puts it in front of the camera.
    base_M_object_ = base_M_camera * scenario_.initial_pose;
    object_placed_ = true;
  }
  r.cMo = base_M_camera.inverse() * base_M_object_;
  const Pose<double> cdMc = scenario_.desired_pose * r.cMo.inverse();
  r.translation_error_m = cdMc.translation().norm();
  r.rotation_error_rad = rotation_angle(cdMc);
  r.joints = q;
  m = simulated_.measure(r.cMo, iteration);
  r.visible_fraction = m.visible_fraction;
  r.threshold = m.threshold;
  return true;
}

void TrackerProcess::send_measurement(const sil::Measurement& m, int iteration, double measure_ms) {
  bool sent = false;
  if (m.visible) {
    const LinkStatus status = link_->moments(m.moments);
    sent = status.ok();
    if (!sent) log("image %d: moments not sent: %s", iteration, describe(status));
  }
  const LinkStatus status =
      link_->tracking(sent ? protocol::TrackingState::tracking : protocol::TrackingState::lost, iteration + 1, measure_ms);
  if (!status.ok()) log("image %d: tracking status not sent: %s", iteration, describe(status));
}

bool TrackerProcess::finished(const sil::IterationRecord& r) {
  if (r.state != logged_state_) {
    log("image %d: controller %s -> %s%s%s", r.iteration, protocol::to_string(logged_state_), protocol::to_string(r.state),
        r.fault != protocol::FaultCode::none ? ", fault: " : "",
        r.fault != protocol::FaultCode::none ? protocol::to_string(r.fault) : "");
    logged_state_ = r.state;
  }
  if (r.state == SupervisorState::converged && converged_at_ < 0) converged_at_ = r.iteration;
  if (r.state == SupervisorState::fault) {
    stop_reason_ = std::string("fault: ") + protocol::to_string(r.fault);
    return true;
  }
  if (converged_at_ >= 0 && scenario_.run.stop_when_converged &&
      r.iteration + 1 > converged_at_ + scenario_.run.extra_iterations) {
    stop_reason_ = "converged";
    return true;
  }
  if (r.iteration + 1 >= max_iterations_) {
    stop_reason_ = "iteration limit";
    return true;
  }
  return false;
}

int TrackerProcess::run() {
  hal::install_stop_handlers();
  start_controller();
  const double frame_period_s = options_.rate_hz > 0.0 ? 1.0 / options_.rate_hz : scenario_.controller.period_ms * 1e-3;
  double next_frame = monotonic_s();
  for (int k = 0;; ++k) {
    if (hal::stop_requested()) {
      stop_reason_ = "stop signal";
      break;
    }
    if (!options_.lockstep) {
      sleep_until_monotonic(next_frame);
      next_frame = std::max(next_frame + frame_period_s, monotonic_s());  // late frames do not bunch up
      link_->poll();
    }
    sil::IterationRecord r;
    sil::Measurement m;
    ImageTiming timing;
    timing.image_time_s = realtime_s();
    const double t0 = monotonic_s();
    if (!acquire(k, r, m)) break;
    timing.measure_ms = (monotonic_s() - t0) * 1e3;
    const int answered = link_->telemetry().joint_positions;
    send_measurement(m, k, timing.measure_ms);
    if (options_.lockstep && !wait_for_telemetry(answered, options_.timeout_s)) {
      stop_reason_ = hal::stop_requested() ? "stop signal" : "the controller stopped answering";
      break;
    }
    const ControllerTelemetry& t = link_->telemetry();
    r.state = t.state;
    r.fault = t.fault;
    r.error_norm = t.error_norm;
    r.velocity = t.camera_velocity;
    records_.push_back(r);
    timings_.push_back(timing);
    if (options_.display || !options_.video.empty()) show(m);
    if (!options_.quiet && k % 25 == 0) {
      log("image %d: |s-s*| %.4f  |v| %.3f m/s  error %.2f mm %.3f deg  %s", k, r.error_norm,
          r.velocity.head<3>().norm(), r.translation_error_m * 1e3, r.rotation_error_rad / kDegree,
          protocol::to_string(r.state));
    }
    if (finished(r)) break;
  }
  // Whatever ended the run, the controller is left idle: zero velocity, nothing moving.
  (void)link_->command(CommandCode::disable);
  const sil::RunSummary s = summary();
  log("%s after %d images (%s): error %.3f mm, %.4f deg", s.converged ? "converged" : "did not converge", s.iterations,
      s.stop_reason.c_str(), s.final_translation_error_mm, s.final_rotation_error_deg);
  write_outputs();
  return s.converged ? 0 : 3;
}

sil::RunSummary TrackerProcess::summary() const {
  sil::RunSummary s;
  s.scenario = scenario_.name;
  sil::summarise_records(records_, s);
  s.converged_at = converged_at_;
  s.converged = converged_at_ >= 0 && !records_.empty() && records_.back().state == SupervisorState::converged;
  s.stop_reason = stop_reason_;
  return s;
}

void TrackerProcess::show(const sil::Measurement& m) {
  if (m.image.empty()) return;  // point sets have no image
  const MomentDrawing current{m.moments, principal_axis(m.moments), {}};
  const MomentDrawing goal{desired_.moments, principal_axis(desired_.moments), {}};
  const cv::Mat overlay = draw_moment_overlay(m.image, scenario_.tracker_camera, current, &goal);
  if (!options_.video.empty()) {
    if (!recorder_.isOpened()) {
      const double fps = options_.rate_hz > 0.0 ? options_.rate_hz : 1000.0 / scenario_.controller.period_ms;
      recorder_.open(options_.video, cv::VideoWriter::fourcc('m', 'p', '4', 'v'), fps, overlay.size());
      if (!recorder_.isOpened()) throw std::runtime_error(options_.video + ": cannot write the video");
    }
    recorder_.write(overlay);
  }
  if (options_.display) {
    cv::imshow("vs-tracker", overlay);
    cv::waitKey(1);
  }
}

void TrackerProcess::write_outputs() const {
  if (options_.out.empty()) return;
  std::error_code ec;
  std::filesystem::create_directories(options_.out, ec);
  if (ec) throw std::runtime_error(options_.out + ": cannot create the output folder: " + ec.message());
  const std::filesystem::path dir(options_.out);
  std::ofstream csv(dir / "log.csv");
  csv << "iteration,image_time_s,measure_ms,state,fault,error_norm,translation_error_mm,rotation_error_deg,"
         "visible_fraction,vx,vy,vz,wx,wy,wz,q1,q2,q3,q4,q5,q6\n";
  csv.precision(12);
  for (std::size_t k = 0; k < records_.size(); ++k) {
    const sil::IterationRecord& r = records_[k];
    csv << r.iteration << ',' << timings_[k].image_time_s << ',' << timings_[k].measure_ms << ','
        << protocol::to_string(r.state) << ',' << protocol::to_string(r.fault) << ',' << r.error_norm << ','
        << r.translation_error_m * 1e3 << ',' << r.rotation_error_rad / kDegree << ',' << r.visible_fraction;
    for (int i = 0; i < 6; ++i) csv << ',' << r.velocity(i);
    for (int i = 0; i < 6; ++i) csv << ',' << r.joints(i);
    csv << '\n';
  }
  std::ofstream json(dir / "summary.json");
  sil::write_summary_json(summary(), json);
  if (!csv || !json) throw std::runtime_error(options_.out + ": cannot write log.csv or summary.json");
}

}  // namespace vservo::process
