#include "vservo/runner/run_plots.hpp"

#include <algorithm>
#include <filesystem>
#include <optional>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>

#include "vservo/plot/figure_layout.hpp"
#include "vservo/plot/line_plot.hpp"
#include "vservo/plot/palette.hpp"
#include "vservo/plot/png_file.hpp"
#include "vservo/plot/trajectory_plot.hpp"

namespace vservo::runner {

namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

std::vector<double> iterations(const std::vector<IterationRecord>& records) {
  std::vector<double> t;
  t.reserve(records.size());
  for (const IterationRecord& r : records) t.push_back(static_cast<double>(r.iteration));
  return t;
}

template <typename Value>
plot::Series series(const std::string& name, const std::vector<IterationRecord>& records, Value value) {
  plot::Series s;
  s.name = name;
  s.x = iterations(records);
  for (const IterationRecord& r : records) s.y.push_back(value(r));
  return s;
}

plot::LinePlot feature_error_plot(const std::vector<IterationRecord>& records, const RunPictures& pictures) {
  plot::LinePlot p;
  p.title = "Feature errors s - s* (" + pictures.title + ")";
  p.x_label = "iteration";
  p.y_label = "s - s*";
  for (int k = 0; k < 6; ++k) {
    p.series.push_back(series(pictures.names[static_cast<std::size_t>(k)], records,
                              [k](const IterationRecord& r) { return r.error(k); }));
  }
  return p;
}

std::vector<plot::LinePlot> velocity_plots(const std::vector<IterationRecord>& records) {
  plot::LinePlot linear;
  linear.title = "Camera velocity, translation";
  linear.x_label = "iteration";
  linear.y_label = "v (cm/s)";
  const char* v_names[] = {"vx", "vy", "vz"};
  const char* w_names[] = {"wx", "wy", "wz"};
  for (int k = 0; k < 3; ++k) {
    linear.series.push_back(
        series(v_names[k], records, [k](const IterationRecord& r) { return 100.0 * r.velocity(k); }));
  }
  plot::LinePlot angular;
  angular.title = "Camera velocity, rotation";
  angular.x_label = "iteration";
  angular.y_label = "w (deg/s)";
  for (int k = 0; k < 3; ++k) {
    angular.series.push_back(
        series(w_names[k], records, [k](const IterationRecord& r) { return kRadToDeg * r.velocity(3 + k); }));
  }
  return {linear, angular};
}

// The paper's Figure 5 a–b: the object's pose in the camera frame, cMo, over the run, each
// coordinate with its desired value as a dashed line of the same colour when it is known.
template <typename Coordinate>
plot::LinePlot pose_plot(const std::string& title, const std::string& y_label, const char* const (&names)[3],
                         const std::vector<IterationRecord>& records, const std::optional<Pose<double>>& desired,
                         Coordinate coordinate) {
  plot::LinePlot p;
  p.title = title;
  p.x_label = "iteration";
  p.y_label = y_label;
  for (int k = 0; k < 3; ++k) {
    p.series.push_back(series(names[k], records, [&](const IterationRecord& r) { return coordinate(r.cMo)(k); }));
    p.series.back().colour = plot::palette_colour(static_cast<std::size_t>(k));
  }
  if (desired) {
    const Eigen::Vector3d goal = coordinate(*desired);
    const double first = records.front().iteration;
    const double last = records.back().iteration;
    for (int k = 0; k < 3; ++k) {
      plot::Series s;  // no name: the legend keeps to the measured coordinates
      s.x = {first, last};
      s.y = {goal(k), goal(k)};
      s.colour = plot::palette_colour(static_cast<std::size_t>(k));
      s.width_px = 1.5;
      s.dashed = true;
      p.series.push_back(s);
    }
  }
  return p;
}

plot::LinePlot pose_translation_plot(const std::vector<IterationRecord>& records, const RunPictures& pictures) {
  static const char* const names[3] = {"tx", "ty", "tz"};
  return pose_plot("Object pose in the camera frame, translation (desired dashed)", "cMo translation (cm)", names,
                   records, pictures.desired_cMo,
                   [](const Pose<double>& cMo) -> Eigen::Vector3d { return 100.0 * cMo.translation(); });
}

plot::LinePlot pose_rotation_plot(const std::vector<IterationRecord>& records, const RunPictures& pictures) {
  static const char* const names[3] = {"tux", "tuy", "tuz"};
  return pose_plot("Object pose in the camera frame, rotation (desired dashed)", "cMo theta u (deg)", names, records,
                   pictures.desired_cMo, [](const Pose<double>& cMo) -> Eigen::Vector3d {
                     return kRadToDeg * theta_u(Eigen::Matrix3d(cMo.linear()));
                   });
}

plot::Trajectory3dPlot trajectory_plot(const std::vector<IterationRecord>& records, const RunPictures& pictures) {
  plot::Trajectory3dPlot p;
  p.title = "Camera trajectory (object frame, m)";
  for (const IterationRecord& r : records) p.path.emplace_back(r.cMo.inverse().translation());
  for (const std::vector<Eigen::Vector3d>& outline : pictures.object_outlines) {
    std::vector<Eigen::Vector3d> closed = outline;
    if (!closed.empty()) closed.push_back(closed.front());
    p.outlines.push_back(closed);
  }
  if (pictures.desired_cMo) p.markers.push_back({pictures.desired_cMo->inverse().translation(), "desired", {}});
  // A few camera frames along the way, so that the rotation shows too.
  const std::size_t n = records.size();
  for (std::size_t k = 0; k < n; k += std::max<std::size_t>(1, n / 6)) p.camera_poses.push_back(records[k].cMo.inverse());
  if (n > 0) p.camera_poses.push_back(records.back().cMo.inverse());
  return p;
}

void write_image(const cv::Mat& image, const std::string& path, std::vector<std::string>& written) {
  if (image.empty()) return;
  if (!cv::imwrite(path, image)) throw std::runtime_error("cannot write " + path);
  written.push_back(path);
}

bool all_known(const std::vector<IterationRecord>& records, bool IterationRecord::*known) {
  return std::all_of(records.begin(), records.end(), [known](const IterationRecord& r) { return r.*known; });
}

}  // namespace

std::vector<std::string> write_run_plots(const std::vector<IterationRecord>& records, const RunPictures& pictures,
                                         const std::string& dir) {
  std::vector<std::string> written;
  if (records.empty()) return written;
  const std::filesystem::path d(dir);
  const auto path = [&](const char* name) { return (d / name).string(); };
  if (all_known(records, &IterationRecord::error_known)) {
    plot::save_png(plot::render(feature_error_plot(records, pictures)), path("feature_errors.png"));
    written.push_back(path("feature_errors.png"));
  }
  plot::save_png(plot::render_column(velocity_plots(records)), path("camera_velocity.png"));
  written.push_back(path("camera_velocity.png"));
  if (all_known(records, &IterationRecord::truth_known)) {
    plot::save_png(plot::render(trajectory_plot(records, pictures)), path("trajectory.png"));
    written.push_back(path("trajectory.png"));
    plot::save_png(plot::render(pose_translation_plot(records, pictures)), path("pose_translation.png"));
    written.push_back(path("pose_translation.png"));
    plot::save_png(plot::render(pose_rotation_plot(records, pictures)), path("pose_rotation.png"));
    written.push_back(path("pose_rotation.png"));
  }
  write_image(pictures.desired_image, path("desired.png"), written);
  write_image(pictures.initial_image, path("initial.png"), written);
  write_image(pictures.final_image, path("final.png"), written);
  return written;
}

}  // namespace vservo::runner
