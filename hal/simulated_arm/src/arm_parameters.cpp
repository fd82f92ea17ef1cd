#include "vservo/hal/arm_parameters.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <opencv2/core.hpp>

namespace vservo::hal {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegree = kPi / 180.0;

void require(bool ok, const std::string& field, const std::string& what) {
  if (!ok) throw ArmParameterError("arm parameter '" + field + "': " + what);
}

void require_finite_positive(double value, const std::string& field) {
  require(std::isfinite(value), field, "not finite");
  require(value > 0.0, field, "must be > 0");
}

// R = Rx(rx) Ry(ry) Rz(rz): ViSP's vpRxyzVector, the form of its hand-eye files.
Eigen::Matrix3d rotation_xyz(const Eigen::Vector3d& angles) {
  return (Eigen::AngleAxisd(angles.x(), Eigen::Vector3d::UnitX()) *
          Eigen::AngleAxisd(angles.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(angles.z(), Eigen::Vector3d::UnitZ()))
      .toRotationMatrix();
}

// The inverse of rotation_xyz, ry in [−90°, 90°]: R₀₂ = sin ry and (R₁₂, R₂₂) = cos ry (−sin rx,
// cos rx) give ry and rx (at ry = ±90°, the gimbal lock, rx = atan2(R₂₁, R₁₁) with rz = 0); rz then
// comes from Rz(rz) = (Rx(rx) Ry(ry))ᵀ R, which absorbs the error of rx near the lock.
Eigen::Vector3d xyz_angles(const Eigen::Matrix3d& r) {
  const double cos_ry = std::hypot(r(1, 2), r(2, 2));
  const double ry = std::atan2(r(0, 2), cos_ry);
  const double rx = cos_ry > 1e-12 ? std::atan2(-r(1, 2), r(2, 2)) : std::atan2(r(2, 1), r(1, 1));
  const Eigen::Matrix3d rz = rotation_xyz(Eigen::Vector3d(rx, ry, 0.0)).transpose() * r;
  return {rx, ry, std::atan2(rz(1, 0), rz(0, 0))};
}

// --- reading ----------------------------------------------------------------------------------

double number_at(const cv::FileNode& node, const std::string& field) {
  require(!node.empty() && !node.isNone(), field, "missing");
  require(node.isReal() || node.isInt(), field, "not a number");
  const auto value = static_cast<double>(node);
  require(std::isfinite(value), field, "not finite");
  return value;
}

std::vector<double> numbers_at(const cv::FileNode& node, const std::string& field, std::size_t size) {
  require(!node.empty() && !node.isNone(), field, "missing");
  require(node.isSeq(), field, "not a list");
  require(node.size() == size, field, "has " + std::to_string(node.size()) + " values, wants " + std::to_string(size));
  std::vector<double> values;
  for (std::size_t i = 0; i < size; ++i) {
    values.push_back(number_at(node[static_cast<int>(i)], field + "[" + std::to_string(i) + "]"));
  }
  return values;
}

template <int N>
Eigen::Matrix<double, N, 1> vector_at(const cv::FileNode& root, const std::string& field, double unit) {
  const std::vector<double> values = numbers_at(root[field], field, static_cast<std::size_t>(N));
  Eigen::Matrix<double, N, 1> v;
  for (int i = 0; i < N; ++i) v(i) = values[static_cast<std::size_t>(i)] * unit;
  return v;
}

DhJoint joint_at(const cv::FileNode& node, const std::string& field) {
  require(node.isMap(), field, "not a map of a, alpha_deg, d, theta_offset_deg");
  DhJoint joint;
  joint.a = number_at(node["a"], field + ".a");
  joint.alpha = number_at(node["alpha_deg"], field + ".alpha_deg") * kDegree;
  joint.d = number_at(node["d"], field + ".d");
  joint.theta_offset = number_at(node["theta_offset_deg"], field + ".theta_offset_deg") * kDegree;
  return joint;
}

ArmParameters parameters_from(const cv::FileNode& root) {
  ArmParameters p;
  const cv::FileNode name = root["name"];
  require(!name.empty() && !name.isNone(), "name", "missing");
  require(name.isString(), "name", "not a string");
  p.name = static_cast<std::string>(name);
  const cv::FileNode joints = root["joints"];
  require(!joints.empty() && !joints.isNone(), "joints", "missing");
  require(joints.isSeq(), "joints", "not a list");
  require(joints.size() == 6, "joints", "has " + std::to_string(joints.size()) + " joints, wants 6");
  for (int i = 0; i < 6; ++i) {
    p.joints[static_cast<std::size_t>(i)] = joint_at(joints[i], "joints[" + std::to_string(i) + "]");
  }
  p.joint_lower = vector_at<6>(root, "joint_lower_deg", kDegree);
  p.joint_upper = vector_at<6>(root, "joint_upper_deg", kDegree);
  p.max_joint_speed = vector_at<6>(root, "max_joint_speed_deg_s", kDegree);
  p.home = vector_at<6>(root, "home_deg", kDegree);
  p.flange_M_camera = Pose<double>::Identity();
  p.flange_M_camera.translation() = vector_at<3>(root, "camera_translation", 1.0);
  p.flange_M_camera.linear() = rotation_xyz(vector_at<3>(root, "camera_rotation_xyz_deg", kDegree));
  p.max_translation_speed = number_at(root["max_translation_speed"], "max_translation_speed");
  p.max_rotation_speed = number_at(root["max_rotation_speed_deg_s"], "max_rotation_speed_deg_s") * kDegree;
  p.singular_value_threshold = number_at(root["singular_value_threshold"], "singular_value_threshold");
  p.max_damping = number_at(root["max_damping"], "max_damping");
  p.singular_tolerance = number_at(root["singular_tolerance"], "singular_tolerance");
  p.limit_lookahead = number_at(root["limit_lookahead"], "limit_lookahead");
  p.max_integration_step = number_at(root["max_integration_step"], "max_integration_step");
  return p;
}

// --- writing ----------------------------------------------------------------------------------

template <typename Vector>
void write_vector(cv::FileStorage& file, const std::string& key, const Vector& v, double unit) {
  std::vector<double> values;
  for (Eigen::Index i = 0; i < v.size(); ++i) values.push_back(v(i) / unit);
  file << key << values;
}

}  // namespace

ArmParameters viper850_parameters() {
  // ViSP's vpViper: a1 = 0.075, a2 = 0.365, a3 = 0.090, d1 = 0.335, d4 = 0.405, d6 = 0.080 m, in
  // its standard DH table; its seventh row (d6 along z) is folded into the sixth.
  ArmParameters p;
  p.name = "viper850";
  p.joints = {{{0.075, -90.0 * kDegree, 0.335, 0.0},
               {0.365, 0.0, 0.0, 0.0},
               {0.090, -90.0 * kDegree, 0.0, -180.0 * kDegree},
               {0.0, 90.0 * kDegree, 0.405, 0.0},
               {0.0, -90.0 * kDegree, 0.0, 0.0},
               {0.0, 0.0, 0.080, -180.0 * kDegree}}};
  p.joint_lower << -170.0, -190.0, -29.0, -190.0, -120.0, -360.0;
  p.joint_upper << 170.0, 45.0, 256.0, 190.0, 120.0, 360.0;
  p.joint_lower *= kDegree;
  p.joint_upper *= kDegree;
  // Not ViSP's (it bounds every joint by its 0.7 rad/s rotation limit): 90°/s for the arm, 180°/s
  // for the wrist, so that the Cartesian limits bind first away from singularities.
  p.max_joint_speed << 90.0, 90.0, 90.0, 180.0, 180.0, 180.0;
  p.max_joint_speed *= kDegree;
  p.home = viper850_ready_configuration();
  // ViSP's vpSimulatorViper850, tool TOOL_MARLIN_F033C_CAMERA: eMc from t = (−0.0453, 0.0005,
  // 0.0728) m and Rxyz = (0.07°, 2.76°, −91.50°).
  p.flange_M_camera = Pose<double>::Identity();
  p.flange_M_camera.translation() << -0.0453, 0.0005, 0.0728;
  p.flange_M_camera.linear() = rotation_xyz(Eigen::Vector3d(0.07, 2.76, -91.50) * kDegree);
  p.max_translation_speed = 0.2;
  p.max_rotation_speed = 0.7;
  return p;
}

Vector6d viper850_ready_configuration() {
  Vector6d q;
  q << 0.0, -90.0, 180.0, 0.0, 60.0, 0.0;
  return q * kDegree;
}

void validate(const ArmParameters& p) {
  require(!p.name.empty(), "name", "empty");
  for (int i = 0; i < 6; ++i) {
    const DhJoint& j = p.joints[static_cast<std::size_t>(i)];
    const std::string field = "joints[" + std::to_string(i) + "]";
    require(std::isfinite(j.a) && std::isfinite(j.alpha) && std::isfinite(j.d) && std::isfinite(j.theta_offset), field,
            "not finite");
    const std::string index = "[" + std::to_string(i) + "]";
    require(std::isfinite(p.joint_lower(i)), "joint_lower_deg" + index, "not finite");
    require(std::isfinite(p.joint_upper(i)), "joint_upper_deg" + index, "not finite");
    require(p.joint_lower(i) < p.joint_upper(i), "joint_lower_deg" + index, "must be < joint_upper_deg" + index);
    require_finite_positive(p.max_joint_speed(i), "max_joint_speed_deg_s" + index);
    require(std::isfinite(p.home(i)), "home_deg" + index, "not finite");
    require(p.home(i) >= p.joint_lower(i) && p.home(i) <= p.joint_upper(i), "home_deg" + index,
            "outside the joint limits");
  }
  require(p.flange_M_camera.matrix().allFinite(), "camera", "not finite");
  const Eigen::Matrix3d r = p.flange_M_camera.linear();
  require((r.transpose() * r - Eigen::Matrix3d::Identity()).norm() < 1e-9 && r.determinant() > 0.0,
          "camera_rotation_xyz_deg", "not a rotation");
  require_finite_positive(p.max_translation_speed, "max_translation_speed");
  require_finite_positive(p.max_rotation_speed, "max_rotation_speed_deg_s");
  require_finite_positive(p.singular_value_threshold, "singular_value_threshold");
  require_finite_positive(p.max_damping, "max_damping");
  require_finite_positive(p.singular_tolerance, "singular_tolerance");
  require(p.singular_tolerance < 1.0, "singular_tolerance", "must be < 1");
  require(std::isfinite(p.limit_lookahead) && p.limit_lookahead >= 0.0, "limit_lookahead", "must be >= 0");
  require_finite_positive(p.max_integration_step, "max_integration_step");
}

ArmParameters read_arm_parameters(const std::string& path) {
  cv::FileStorage file;
  try {
    file.open(path, cv::FileStorage::READ);
  } catch (const cv::Exception& e) {
    throw ArmParameterError(path + ": cannot parse: " + e.what());
  }
  if (!file.isOpened()) throw ArmParameterError(path + ": cannot open the arm parameter file");
  try {
    const cv::FileNode root = file.root();
    if (!root.isMap()) throw ArmParameterError("the file is not a map of fields");
    ArmParameters parameters = parameters_from(root);
    validate(parameters);
    return parameters;
  } catch (const ArmParameterError& e) {
    throw ArmParameterError(path + ": " + e.what());
  }
}

void write_arm_parameters(const ArmParameters& p, const std::string& path) {
  validate(p);
  cv::FileStorage file;
  try {
    file.open(path, cv::FileStorage::WRITE | cv::FileStorage::FORMAT_YAML);
  } catch (const cv::Exception& e) {
    throw ArmParameterError(path + ": cannot write: " + e.what());
  }
  if (!file.isOpened()) throw ArmParameterError(path + ": cannot open for writing");
  file << "name" << p.name;
  file << "joints"
       << "[";
  for (const DhJoint& j : p.joints) {
    file << "{"
         << "a" << j.a << "alpha_deg" << j.alpha / kDegree << "d" << j.d << "theta_offset_deg"
         << j.theta_offset / kDegree << "}";
  }
  file << "]";
  write_vector(file, "joint_lower_deg", p.joint_lower, kDegree);
  write_vector(file, "joint_upper_deg", p.joint_upper, kDegree);
  write_vector(file, "max_joint_speed_deg_s", p.max_joint_speed, kDegree);
  write_vector(file, "home_deg", p.home, kDegree);
  write_vector(file, "camera_translation", Eigen::Vector3d(p.flange_M_camera.translation()), 1.0);
  write_vector(file, "camera_rotation_xyz_deg", xyz_angles(p.flange_M_camera.linear()), kDegree);
  file << "max_translation_speed" << p.max_translation_speed;
  file << "max_rotation_speed_deg_s" << p.max_rotation_speed / kDegree;
  file << "singular_value_threshold" << p.singular_value_threshold;
  file << "max_damping" << p.max_damping;
  file << "singular_tolerance" << p.singular_tolerance;
  file << "limit_lookahead" << p.limit_lookahead;
  file << "max_integration_step" << p.max_integration_step;
}

}  // namespace vservo::hal
