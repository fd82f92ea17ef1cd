#include "vservo/hal/arm_parameters.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <ostream>
#include <vector>

#include "vservo/hal/yaml_document.hpp"
#include "vservo/hal/yaml_field_reader.hpp"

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

constexpr double kAny = std::numeric_limits<double>::max();

template <std::size_t N>
Eigen::Matrix<double, static_cast<int>(N), 1> vector_at(YamlFieldReader& r, const std::string& field, double unit) {
  const std::array<double, N> values = r.required_numbers<N>(field, -kAny, kAny);
  Eigen::Matrix<double, static_cast<int>(N), 1> v;
  for (std::size_t i = 0; i < N; ++i) v(static_cast<Eigen::Index>(i)) = values[i] * unit;
  return v;
}

DhJoint joint_at(YamlFieldReader& r) {
  DhJoint joint;
  joint.a = r.required_number("a", -kAny, kAny);
  joint.alpha = r.required_number("alpha_deg", -kAny, kAny) * kDegree;
  joint.d = r.required_number("d", -kAny, kAny);
  joint.theta_offset = r.required_number("theta_offset_deg", -kAny, kAny) * kDegree;
  r.finish();
  return joint;
}

ArmParameters parameters_from(YamlFieldReader& r) {
  ArmParameters p;
  p.name = r.required_text("name");
  r.require("joints");
  std::vector<YamlFieldReader> joints = r.mappings("joints", 6, 6);
  for (std::size_t i = 0; i < 6; ++i) p.joints[i] = joint_at(joints[i]);
  p.joint_lower = vector_at<6>(r, "joint_lower_deg", kDegree);
  p.joint_upper = vector_at<6>(r, "joint_upper_deg", kDegree);
  p.max_joint_speed = vector_at<6>(r, "max_joint_speed_deg_s", kDegree);
  p.home = vector_at<6>(r, "home_deg", kDegree);
  p.flange_M_camera = Pose<double>::Identity();
  p.flange_M_camera.translation() = vector_at<3>(r, "camera_translation", 1.0);
  p.flange_M_camera.linear() = rotation_xyz(vector_at<3>(r, "camera_rotation_xyz_deg", kDegree));
  p.max_translation_speed = r.required_number("max_translation_speed", -kAny, kAny);
  p.max_rotation_speed = r.required_number("max_rotation_speed_deg_s", -kAny, kAny) * kDegree;
  p.singular_value_threshold = r.required_number("singular_value_threshold", -kAny, kAny);
  p.max_damping = r.required_number("max_damping", -kAny, kAny);
  p.singular_tolerance = r.required_number("singular_tolerance", -kAny, kAny);
  p.limit_lookahead = r.required_number("limit_lookahead", -kAny, kAny);
  p.max_integration_step = r.required_number("max_integration_step", -kAny, kAny);
  p.command_timeout = r.number("command_timeout", p.command_timeout, -kAny, kAny);
  r.finish();
  return p;
}

// --- writing ----------------------------------------------------------------------------------

// The shortest decimal text that reads back as the same double.
std::string number_text(double v) {
  std::array<char, 32> buffer{};
  const std::to_chars_result r = std::to_chars(buffer.data(), buffer.data() + buffer.size(), v);
  return std::string(buffer.data(), r.ptr);
}

template <typename Vector>
void write_vector(std::ostream& out, const std::string& key, const Vector& v, double unit) {
  out << key << ": [ ";
  for (Eigen::Index i = 0; i < v.size(); ++i) out << (i > 0 ? ", " : "") << number_text(v(i) / unit);
  out << " ]\n";
}

std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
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
  // Not ViSP's 0.2 m/s and 0.7 rad/s either: a real Viper 850 moves its camera faster, and the
  // paper's §3 servo reaches 23 cm/s and 85°/s; the controller's own limits bind first.
  p.max_translation_speed = 0.6;
  p.max_rotation_speed = M_PI;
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
  require_finite_positive(p.command_timeout, "command_timeout");
}

ArmParameters read_arm_parameters(const std::string& path) {
  try {
    const YamlNode root = read_yaml_file(path);
    if (!root.is_mapping()) throw ArmParameterError(path + ": the file is not a map of fields");
    YamlFieldReader reader(&root, "", path);
    ArmParameters parameters = parameters_from(reader);
    validate(parameters);
    return parameters;
  } catch (const YamlError& e) {
    if (e.field().empty()) throw ArmParameterError(e.what());
    const std::string line = e.line() > 0 ? ":" + std::to_string(e.line()) : std::string();
    throw ArmParameterError(e.source() + line + ": arm parameter '" + e.field() + "': " + e.problem());
  } catch (const ArmParameterError& e) {
    if (std::string(e.what()).rfind(path, 0) == 0) throw;
    throw ArmParameterError(path + ": " + e.what());
  }
}

void write_arm_parameters(const ArmParameters& p, const std::string& path) {
  validate(p);
  std::ofstream out(path);
  if (!out) throw ArmParameterError(path + ": cannot open for writing");
  out << "%YAML:1.0\n---\n";
  out << "name: " << quoted(p.name) << "\n";
  out << "joints:\n";
  for (const DhJoint& j : p.joints) {
    out << "  - { a: " << number_text(j.a) << ", alpha_deg: " << number_text(j.alpha / kDegree)
        << ", d: " << number_text(j.d) << ", theta_offset_deg: " << number_text(j.theta_offset / kDegree) << " }\n";
  }
  write_vector(out, "joint_lower_deg", p.joint_lower, kDegree);
  write_vector(out, "joint_upper_deg", p.joint_upper, kDegree);
  write_vector(out, "max_joint_speed_deg_s", p.max_joint_speed, kDegree);
  write_vector(out, "home_deg", p.home, kDegree);
  write_vector(out, "camera_translation", Eigen::Vector3d(p.flange_M_camera.translation()), 1.0);
  write_vector(out, "camera_rotation_xyz_deg", xyz_angles(p.flange_M_camera.linear()), kDegree);
  out << "max_translation_speed: " << number_text(p.max_translation_speed) << "\n";
  out << "max_rotation_speed_deg_s: " << number_text(p.max_rotation_speed / kDegree) << "\n";
  out << "singular_value_threshold: " << number_text(p.singular_value_threshold) << "\n";
  out << "max_damping: " << number_text(p.max_damping) << "\n";
  out << "singular_tolerance: " << number_text(p.singular_tolerance) << "\n";
  out << "limit_lookahead: " << number_text(p.limit_lookahead) << "\n";
  out << "max_integration_step: " << number_text(p.max_integration_step) << "\n";
  out << "command_timeout: " << number_text(p.command_timeout) << "\n";
  out.flush();
  if (!out) throw ArmParameterError(path + ": cannot write");
}

}  // namespace vservo::hal
