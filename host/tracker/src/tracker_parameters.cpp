#include "vservo/tracker/tracker_parameters.hpp"

#include <cmath>
#include <functional>
#include <map>

#include <opencv2/core.hpp>

#include "vservo/host/yaml_file_check.hpp"

namespace vservo::tracker {
namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw TrackerParameterError("invalid tracker parameter: " + what);
}

using Setter = std::function<void(TrackerParameters&, const cv::FileNode&)>;

double number_of(const cv::FileNode& node) {
  if (!node.isReal() && !node.isInt()) {
    throw TrackerParameterError("tracker parameter '" + node.name() + "' is not a number");
  }
  return static_cast<double>(node);
}

int integer_of(const cv::FileNode& node) {
  const double value = number_of(node);
  if (value != std::floor(value) || std::abs(value) > 1e9) {
    throw TrackerParameterError("tracker parameter '" + node.name() + "' is not an integer");
  }
  return static_cast<int>(value);
}

FeatureSet feature_set_of(const cv::FileNode& node) {
  const std::optional<FeatureSet> features = node.isString() ? parse_feature_set(node.string()) : std::nullopt;
  if (!features) throw TrackerParameterError("tracker parameter 'features' must be edge or hybrid");
  return *features;
}

const std::map<std::string, Setter>& setters() {
  static const std::map<std::string, Setter> table = {
      {"mask_size", [](TrackerParameters& p, const cv::FileNode& n) { p.mask_size = integer_of(n); }},
      {"mask_count", [](TrackerParameters& p, const cv::FileNode& n) { p.mask_count = integer_of(n); }},
      {"range", [](TrackerParameters& p, const cv::FileNode& n) { p.range = integer_of(n); }},
      {"threshold", [](TrackerParameters& p, const cv::FileNode& n) { p.threshold = number_of(n); }},
      {"mu1", [](TrackerParameters& p, const cv::FileNode& n) { p.mu1 = number_of(n); }},
      {"mu2", [](TrackerParameters& p, const cv::FileNode& n) { p.mu2 = number_of(n); }},
      {"sample_step", [](TrackerParameters& p, const cv::FileNode& n) { p.sample_step = integer_of(n); }},
      {"angle_appear_deg", [](TrackerParameters& p, const cv::FileNode& n) { p.angle_appear_deg = number_of(n); }},
      {"angle_disappear_deg",
       [](TrackerParameters& p, const cv::FileNode& n) { p.angle_disappear_deg = number_of(n); }},
      {"near_clip", [](TrackerParameters& p, const cv::FileNode& n) { p.near_clip = number_of(n); }},
      {"far_clip", [](TrackerParameters& p, const cv::FileNode& n) { p.far_clip = number_of(n); }},
      {"features", [](TrackerParameters& p, const cv::FileNode& n) { p.features = feature_set_of(n); }},
      {"edge_weight", [](TrackerParameters& p, const cv::FileNode& n) { p.edge_weight = number_of(n); }},
      {"point_weight", [](TrackerParameters& p, const cv::FileNode& n) { p.point_weight = number_of(n); }},
      {"min_face_points", [](TrackerParameters& p, const cv::FileNode& n) { p.min_face_points = integer_of(n); }},
      {"max_face_points", [](TrackerParameters& p, const cv::FileNode& n) { p.max_face_points = integer_of(n); }},
      {"point_spacing_px", [](TrackerParameters& p, const cv::FileNode& n) { p.point_spacing_px = number_of(n); }},
      {"point_min_gradient", [](TrackerParameters& p, const cv::FileNode& n) { p.point_min_gradient = number_of(n); }},
  };
  return table;
}

}  // namespace

const char* to_string(FeatureSet features) { return features == FeatureSet::edge ? "edge" : "hybrid"; }

std::optional<FeatureSet> parse_feature_set(const std::string& text) {
  if (text == "edge") return FeatureSet::edge;
  if (text == "hybrid") return FeatureSet::hybrid;
  return std::nullopt;
}

void validate(const TrackerParameters& p) {
  require(p.mask_size >= 3 && p.mask_size % 2 == 1 && p.mask_size <= 15, "mask_size must be odd, 3..15");
  require(p.mask_count >= 1 && p.mask_count <= 3600, "mask_count must be 1..3600");
  require(p.range >= 1 && p.range <= 100, "range must be 1..100");
  require(std::isfinite(p.threshold) && p.threshold >= 0.0 && p.threshold <= 255.0, "threshold must be in [0, 255]");
  require(std::isfinite(p.mu1) && p.mu1 >= 0.0 && p.mu1 <= 1.0, "mu1 must be in [0, 1]");
  require(std::isfinite(p.mu2) && p.mu2 >= 0.0, "mu2 must be >= 0");
  require(p.sample_step >= 1 && p.sample_step <= 1000, "sample_step must be 1..1000");
  require(p.angle_appear_deg > 0.0 && p.angle_appear_deg <= 90.0, "angle_appear_deg must be in (0, 90]");
  require(p.angle_disappear_deg >= p.angle_appear_deg && p.angle_disappear_deg <= 90.0,
          "angle_disappear_deg must be in [angle_appear_deg, 90]");
  require(std::isfinite(p.near_clip) && p.near_clip > 0.0, "near_clip must be > 0");
  require(std::isfinite(p.far_clip) && p.far_clip > p.near_clip, "far_clip must be > near_clip");
  require(p.features == FeatureSet::edge || p.features == FeatureSet::hybrid, "features must be edge or hybrid");
  require(std::isfinite(p.edge_weight) && p.edge_weight > 0.0 && p.edge_weight <= 100.0,
          "edge_weight must be in (0, 100]");
  require(std::isfinite(p.point_weight) && p.point_weight > 0.0 && p.point_weight <= 100.0,
          "point_weight must be in (0, 100]");
  require(p.min_face_points >= 0 && p.min_face_points <= 1000, "min_face_points must be 0..1000");
  require(p.max_face_points >= p.min_face_points && p.max_face_points <= 1000,
          "max_face_points must be in [min_face_points, 1000]");
  require(std::isfinite(p.point_spacing_px) && p.point_spacing_px >= 1.0 && p.point_spacing_px <= 100.0,
          "point_spacing_px must be in [1, 100]");
  require(std::isfinite(p.point_min_gradient) && p.point_min_gradient >= 0.0 && p.point_min_gradient <= 255.0,
          "point_min_gradient must be in [0, 255]");
}

namespace {

TrackerParameterError unknown_key(const std::string& path, const std::string& key) {
  return TrackerParameterError(path + ": unknown key '" + key + "'");
}

}  // namespace

TrackerParameters load_tracker_parameters(const std::string& path) {
  if (const YamlFileCheck check = check_yaml_file(path); !check.ok) throw TrackerParameterError(check.error);
  cv::FileStorage file;
  try {
    file.open(path, cv::FileStorage::READ);
  } catch (const std::exception& e) {  // cv::Exception, and not only: yaml_file_check.hpp
    throw TrackerParameterError(path + ": cannot parse: " + e.what());
  }
  if (!file.isOpened()) throw TrackerParameterError(path + ": cannot open the parameter file");
  TrackerParameters parameters;
  const cv::FileNode root = file.root();
  if (!root.isMap() && !root.empty()) throw TrackerParameterError(path + ": the file is not a map of keys");
  for (const std::string& key : root.keys()) {
    const auto setter = setters().find(key);
    if (setter == setters().end()) throw unknown_key(path, key);
    try {
      setter->second(parameters, root[key]);
    } catch (const TrackerParameterError& e) {
      throw TrackerParameterError(path + ": " + e.what());
    }
  }
  try {
    validate(parameters);
  } catch (const TrackerParameterError& e) {
    throw TrackerParameterError(path + ": " + e.what());
  }
  return parameters;
}

}  // namespace vservo::tracker
