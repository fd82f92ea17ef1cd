// write_run_plots: which files a run's records give, the pose plots exactly when the poses are known.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "vservo/runner/run_log.hpp"
#include "vservo/runner/run_plots.hpp"

using namespace vservo;
using runner::IterationRecord;

namespace {

// A run of 40 images converging exponentially from a pose 10 cm and 20° off the desired one.
std::vector<IterationRecord> records(bool truth_known) {
  std::vector<IterationRecord> out;
  for (int i = 0; i < 40; ++i) {
    IterationRecord r;
    r.iteration = i;
    r.time_s = 0.02 * i;
    const double decay = std::exp(-0.1 * i);
    r.velocity << 0.1 * decay, -0.05 * decay, 0.02 * decay, 0.0, 0.1 * decay, -0.2 * decay;
    r.truth_known = truth_known;
    r.cMo = Pose<double>::Identity();
    r.cMo.translation() = Eigen::Vector3d(0.1 * decay, 0.0, 0.5);
    r.cMo.linear() = Eigen::AngleAxisd(0.35 * decay, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    out.push_back(r);
  }
  return out;
}

std::string fresh_dir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(VSERVO_TEST_TMP) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

std::vector<std::string> names(const std::vector<std::string>& paths) {
  std::vector<std::string> out;
  for (const std::string& p : paths) out.push_back(std::filesystem::path(p).filename().string());
  return out;
}

runner::RunPictures pictures() {
  runner::RunPictures p;
  p.title = "test";
  p.names = runner::pose_feature_names();
  Pose<double> desired = Pose<double>::Identity();
  desired.translation() = Eigen::Vector3d(0.0, 0.0, 0.5);
  p.desired_cMo = desired;
  return p;
}

}  // namespace

TEST_CASE("write_run_plots_writes_the_pose_plots_when_the_poses_are_known") {
  const std::string dir = fresh_dir("pose_known");
  const std::vector<std::string> written = runner::write_run_plots(records(true), pictures(), dir);
  CHECK(names(written) == std::vector<std::string>{"camera_velocity.png", "trajectory.png", "pose_translation.png",
                                                   "pose_rotation.png"});
  for (const std::string& path : written) {
    INFO(path);
    CHECK(std::filesystem::exists(path));
    CHECK_FALSE(cv::imread(path).empty());
  }
}

TEST_CASE("write_run_plots_writes_the_pose_plots_without_a_desired_pose") {
  const std::string dir = fresh_dir("pose_no_desired");
  runner::RunPictures p = pictures();
  p.desired_cMo.reset();
  const std::vector<std::string> written = runner::write_run_plots(records(true), p, dir);
  CHECK(std::count(written.begin(), written.end(), dir + "/pose_translation.png") == 1);
  CHECK(std::count(written.begin(), written.end(), dir + "/pose_rotation.png") == 1);
}

TEST_CASE("write_run_plots_writes_no_pose_plot_when_a_pose_is_unknown") {
  const std::string dir = fresh_dir("pose_unknown");
  std::vector<IterationRecord> run = records(true);
  run[17].truth_known = false;  // one image without ground truth: no pose curve to draw honestly
  CHECK(names(runner::write_run_plots(run, pictures(), dir)) == std::vector<std::string>{"camera_velocity.png"});
  CHECK_FALSE(std::filesystem::exists(dir + "/pose_translation.png"));
  CHECK_FALSE(std::filesystem::exists(dir + "/pose_rotation.png"));
  CHECK(names(runner::write_run_plots(records(false), pictures(), dir)) ==
        std::vector<std::string>{"camera_velocity.png"});
}
