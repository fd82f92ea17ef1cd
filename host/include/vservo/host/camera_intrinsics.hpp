// Pinhole camera intrinsics with optional lens distortion, read from the YAML file that OpenCV's
// calibration sample writes (camera_matrix, distortion_coefficients, image_width, image_height).
// Pixel (u, v) is (column, row) with its centre at those integer coordinates, as in cv::moments;
// the normalised coordinates are x = (u − u0)/px, y = (v − v0)/py.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace vservo {

struct CameraIntrinsics {
  double px = 600.0;  // focal length in pixels, horizontal
  double py = 600.0;  // focal length in pixels, vertical
  double u0 = 319.5;  // principal point, column
  double v0 = 239.5;  // principal point, row
  int width = 640;
  int height = 480;
  std::vector<double> distortion;  // OpenCV order (k1, k2, p1, p2[, k3[, k4, k5, k6]]), may be empty

  bool has_distortion() const;
  cv::Matx33d camera_matrix() const;
  double normalised_x(double u) const { return (u - u0) / px; }
  double normalised_y(double v) const { return (v - v0) / py; }
};

// A camera file that cannot be used; what() names the file and the field.
class CameraFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Why `camera` is not a camera anyone has (empty when it is plausible): an image of 16 … 8192 pixels
// a side, a field of view between 0.01° and 170° on each axis, pixels of aspect 1:2 … 2:1, the
// principal point inside the image. Finite values outside these are typos or unit mistakes (a
// focal length in millimetres, a principal point in normalised units) that would otherwise run.
struct CameraProblem {
  std::string field;  // "width", "height", "px", "py" or "principal_point"; empty: none
  std::string what;
};
CameraProblem camera_problem(const CameraIntrinsics& camera);

// Throws CameraFileError naming the file and the field, also for an implausible camera.
CameraIntrinsics load_camera_intrinsics(const std::string& path);
void save_camera_intrinsics(const CameraIntrinsics& camera, const std::string& path);

}  // namespace vservo
