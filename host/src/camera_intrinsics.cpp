#include "vservo/host/camera_intrinsics.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include <opencv2/core/persistence.hpp>

#include "vservo/host/yaml_file_check.hpp"

namespace vservo {

bool CameraIntrinsics::has_distortion() const {
  return std::any_of(distortion.begin(), distortion.end(), [](double k) { return k != 0.0; });
}

cv::Matx33d CameraIntrinsics::camera_matrix() const { return {px, 0.0, u0, 0.0, py, v0, 0.0, 0.0, 1.0}; }

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw CameraFileError(path + ": " + what);
}

int read_positive_int(const cv::FileStorage& fs, const std::string& path, const char* key) {
  const cv::FileNode node = fs[key];
  if (node.empty()) fail(path, std::string("missing field '") + key + "'");
  if (!node.isInt()) fail(path, std::string("field '") + key + "' must be an integer");
  const int value = static_cast<int>(node);
  if (value <= 0) fail(path, std::string("field '") + key + "' must be positive");
  return value;
}

// At most `max_entries` entries. The header is checked first: OpenCV allocates rows x cols before it
// reads the data, and takes a malformed size ("rows:   rows: 1") as an arbitrary one, gigabytes.
cv::Mat read_matrix(const cv::FileStorage& fs, const std::string& path, const char* key, int max_entries) {
  const cv::FileNode node = fs[key];
  if (node.empty()) fail(path, std::string("missing field '") + key + "'");
  const cv::FileNode rows = node.isMap() ? node["rows"] : cv::FileNode();
  const cv::FileNode cols = node.isMap() ? node["cols"] : cv::FileNode();
  if (!rows.isInt() || !cols.isInt()) {
    fail(path, std::string("field '") + key + "' is not an opencv-matrix (integer rows and cols)");
  }
  const int r = static_cast<int>(rows);
  const int c = static_cast<int>(cols);
  if (r < 1 || c < 1 || r > max_entries || c > max_entries || r * c > max_entries) {
    fail(path, std::string("field '") + key + "' has " + std::to_string(r) + "x" + std::to_string(c) +
                   " entries, more than its " + std::to_string(max_entries) + " or none");
  }
  cv::Mat m;
  try {
    node >> m;
  } catch (const cv::Exception&) {
    fail(path, std::string("field '") + key + "' is not an opencv-matrix");
  }
  if (m.empty()) fail(path, std::string("field '") + key + "' is not an opencv-matrix");
  m.convertTo(m, CV_64F);
  for (auto it = m.begin<double>(); it != m.end<double>(); ++it) {
    if (!std::isfinite(*it)) fail(path, std::string("field '") + key + "' has a non-finite entry");
  }
  return m;
}

std::string pixels(double v) {
  std::ostringstream out;
  out << v << " px";
  return out.str();
}

// The focal length (px) at which `side` pixels span `degrees` of field of view.
double focal_for_field_of_view(int side, double degrees) {
  return 0.5 * side / std::tan(0.5 * degrees * M_PI / 180.0);
}

CameraProblem focal_problem(const char* name, double focal, int side) {
  if (!(focal >= focal_for_field_of_view(side, 170.0))) {
    return {name, std::string(name) + " " + pixels(focal) + " gives a field of view above 170° over " +
                      std::to_string(side) + " pixels (at least " + pixels(focal_for_field_of_view(side, 170.0)) + ")"};
  }
  if (!(focal <= focal_for_field_of_view(side, 0.01))) {
    return {name, std::string(name) + " " + pixels(focal) + " gives a field of view below 0.01° over " +
                      std::to_string(side) + " pixels"};
  }
  return {};
}

CameraProblem side_problem(const char* name, int side) {
  if (side >= 16 && side <= 8192) return {};
  return {name, std::string(name) + " " + std::to_string(side) + " pixels: must be 16 … 8192"};
}

}  // namespace

CameraProblem camera_problem(const CameraIntrinsics& c) {
  const std::array<CameraProblem, 4> each = {side_problem("width", c.width), side_problem("height", c.height),
                                              focal_problem("px", c.px, c.width), focal_problem("py", c.py, c.height)};
  const auto* const first = std::find_if(each.begin(), each.end(), [](const CameraProblem& p) { return !p.field.empty(); });
  if (first != each.end()) return *first;
  if (!(c.px <= 2.0 * c.py && c.py <= 2.0 * c.px)) {
    return {"py", "px " + pixels(c.px) + " and py " + pixels(c.py) + ": pixels more than twice as wide as high or high as wide"};
  }
  if (!(c.u0 >= 0.0 && c.u0 <= c.width - 1.0 && c.v0 >= 0.0 && c.v0 <= c.height - 1.0)) {
    std::ostringstream out;
    out << "principal point (" << c.u0 << ", " << c.v0 << ") outside the " << c.width << "x" << c.height << " image";
    return {"principal_point", out.str()};
  }
  return {};
}

CameraIntrinsics load_camera_intrinsics(const std::string& path) {
  if (const YamlFileCheck check = check_yaml_file(path); !check.ok) throw CameraFileError(check.error);
  cv::FileStorage fs;
  try {
    if (!fs.open(path, cv::FileStorage::READ)) fail(path, "cannot open camera file");
  } catch (const cv::Exception& e) {
    fail(path, "not a valid OpenCV YAML/XML file (" + std::string(e.err) + ")");
  } catch (const std::exception& e) {  // not only cv::Exception: yaml_file_check.hpp
    fail(path, "not a valid OpenCV YAML/XML file (" + std::string(e.what()) + ")");
  }
  // A field of anything but a map is an OpenCV assertion (cv::Exception), not an absent field.
  if (!fs.root().isMap()) fail(path, "not a camera file: its top level is not a map of fields");
  CameraIntrinsics camera;
  camera.width = read_positive_int(fs, path, "image_width");
  camera.height = read_positive_int(fs, path, "image_height");

  const cv::Mat k = read_matrix(fs, path, "camera_matrix", 9);
  if (k.rows != 3 || k.cols != 3) fail(path, "field 'camera_matrix' must be 3x3");
  camera.px = k.at<double>(0, 0);
  camera.py = k.at<double>(1, 1);
  camera.u0 = k.at<double>(0, 2);
  camera.v0 = k.at<double>(1, 2);
  if (!(camera.px > 0.0) || !(camera.py > 0.0)) fail(path, "field 'camera_matrix' must have positive focal lengths");
  if (k.at<double>(0, 1) != 0.0) fail(path, "field 'camera_matrix' has a skew term, which vservo does not model");

  const cv::Mat d = read_matrix(fs, path, "distortion_coefficients", 8);
  const int count = static_cast<int>(d.total());
  if (count != 4 && count != 5 && count != 8) {
    fail(path, "field 'distortion_coefficients' must have 4, 5 or 8 entries");
  }
  camera.distortion.assign(d.begin<double>(), d.end<double>());
  if (const CameraProblem problem = camera_problem(camera); !problem.field.empty()) {
    const bool size = problem.field == "width" || problem.field == "height";
    fail(path, (size ? "field 'image_" + problem.field + "'" : std::string("field 'camera_matrix'")) + ": " + problem.what);
  }
  return camera;
}

void save_camera_intrinsics(const CameraIntrinsics& camera, const std::string& path) {
  cv::FileStorage fs(path, cv::FileStorage::WRITE);
  if (!fs.isOpened()) throw CameraFileError(path + ": cannot write camera file");
  fs << "image_width" << camera.width << "image_height" << camera.height;
  fs << "camera_matrix" << cv::Mat(camera.camera_matrix());
  std::vector<double> d = camera.distortion;
  if (d.empty()) d.assign(5, 0.0);
  fs << "distortion_coefficients" << cv::Mat(d).reshape(1, 1);
}

}  // namespace vservo
