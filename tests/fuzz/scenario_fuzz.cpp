// libFuzzer target of the scenario reader (sim/sil scenario_file, through cv::FileStorage and
// host's FieldReader): the fuzzed bytes as a scenario file, loaded by load_scenario. Asserted (abort
// otherwise): it throws only ScenarioError (SettingsError), whose message names the file; a
// scenario that loads has its poses in front of the camera and within 10 m, a plausible camera and
// tracker camera, and its lighting phases in order from iteration 0. Any other exception (an
// OpenCV one escaping) reaches libFuzzer, which reports it. Built with clang by scripts/fuzz.sh,
// linked with OpenCV (the CTest test scenario_fuzz runs it for 30 s).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "check.hpp"
#include "input_file.hpp"
#include "vservo/host/opencv_log.hpp"
#include "vservo/sil/scenario_file.hpp"

namespace {

using namespace vservo;

using vservo::fuzz::check;

void check_pose(const Pose<double>& pose) {
  check(pose.matrix().allFinite());
  check(pose.translation().z() > 0.0 && pose.translation().norm() <= 10.0);
}

void check_scenario(const sil::Scenario& s) {
  check_pose(s.desired_pose);
  check_pose(s.initial_pose);
  check(camera_problem(s.camera).field.empty());
  check(camera_problem(s.tracker_camera).field.empty());
  check(!s.lighting.empty() && s.lighting.front().from_iteration == 0);
  for (std::size_t k = 1; k < s.lighting.size(); ++k) {
    check(s.lighting[k].from_iteration > s.lighting[k - 1].from_iteration);
  }
  check(s.desired_frames >= 1);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool quiet = [] {
    silence_opencv_log();  // a refused file is the normal case: no OpenCV log line for each
    return true;
  }();
  (void)quiet;
  static fuzz::InputFile file(".yaml");
  const std::string& path = file.write(data, size);
  try {
    check_scenario(sil::load_scenario(path));
  } catch (const sil::ScenarioError& e) {
    check(std::string(e.what()).rfind(path, 0) == 0);
  }
  return 0;
}
