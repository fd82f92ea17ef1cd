// libFuzzer target of the camera file reader (host camera_intrinsics): the fuzzed bytes as a YAML
// file, loaded by load_camera_intrinsics. Asserted (abort otherwise): it throws only
// CameraFileError, with a message naming the file; a camera that loads is a plausible one
// (camera_problem finds nothing: finite, positive focal lengths, the principal point in the image,
// 4, 5 or 8 distortion coefficients, all finite) and saves to a file that loads back the same.
// Any other exception (an OpenCV one escaping) reaches libFuzzer, which reports it. Built with clang
// by scripts/fuzz.sh, linked with OpenCV (the CTest test camera_fuzz runs it for 30 s).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "check.hpp"
#include "input_file.hpp"
#include "vservo/host/camera_intrinsics.hpp"
#include "vservo/host/opencv_log.hpp"

namespace {

using namespace vservo;

using vservo::fuzz::check;

bool close(double a, double b) { return std::abs(a - b) <= 1e-12 * std::max(1.0, std::abs(a)); }

bool finite(const std::vector<double>& values) {
  return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool quiet = [] {
    silence_opencv_log();  // a refused file is the normal case: no OpenCV log line for each
    return true;
  }();
  static fuzz::InputFile file(".yaml");
  static fuzz::InputFile saved(".saved.yaml");
  (void)quiet;
  const std::string& path = file.write(data, size);
  CameraIntrinsics camera;
  try {
    camera = load_camera_intrinsics(path);
  } catch (const CameraFileError& e) {
    check(std::string(e.what()).rfind(path, 0) == 0);
    return 0;
  }
  check(camera_problem(camera).field.empty());
  check(std::isfinite(camera.u0) && std::isfinite(camera.v0) && camera.px > 0.0 && camera.py > 0.0);
  const std::size_t coefficients = camera.distortion.size();
  check((coefficients == 4 || coefficients == 5 || coefficients == 8) && finite(camera.distortion));
  // What loads, saves to a file that loads back the same camera.
  save_camera_intrinsics(camera, saved.path());
  const CameraIntrinsics again = load_camera_intrinsics(saved.path());
  check(again.width == camera.width && again.height == camera.height);
  check(close(again.px, camera.px) && close(again.py, camera.py) && close(again.u0, camera.u0) &&
        close(again.v0, camera.v0));
  check(again.distortion.size() == coefficients);
  for (std::size_t k = 0; k < coefficients; ++k) check(close(again.distortion[k], camera.distortion[k]));
  return 0;
}
