#include "vservo/tracker/pose_file.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <system_error>

namespace vservo::tracker {

namespace {

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

// from_chars: locale-independent, and strict (no trailing characters), plus the '+' that ViSP's
// iostream reading accepts.
bool parse_number(std::string_view s, double& value) {
  if (s.size() > 1 && s.front() == '+' && s[1] != '-' && s[1] != '+') s.remove_prefix(1);
  const char* end = s.data() + s.size();
  const auto [ptr, ec] = std::from_chars(s.data(), end, value, std::chars_format::general);
  return ec == std::errc() && ptr == end;
}

std::string echo(std::string_view s) {
  std::string out;
  for (std::size_t i = 0; i < s.size() && i < 40; ++i) {
    const auto c = static_cast<unsigned char>(s[i]);
    out += (c >= 0x20 && c < 0x7f) ? static_cast<char>(c) : '?';
  }
  return "'" + out + (s.size() > 40 ? "...'" : "'");
}

PoseFileResult failure(std::string message) {
  PoseFileResult r;
  r.error = std::move(message);
  return r;
}

}  // namespace

PoseFileResult parse_pose_text(std::string_view text) {
  std::array<double, 6> v{};
  std::size_t count = 0;
  int line = 1;
  std::size_t i = 0;
  while (i < text.size()) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      ++i;
    } else if (is_blank(c)) {
      ++i;
    } else if (c == '#') {
      while (i < text.size() && text[i] != '\n') ++i;
    } else {
      const std::size_t start = i;
      while (i < text.size() && text[i] != '\n' && text[i] != '#' && !is_blank(text[i])) ++i;
      const std::string_view token = text.substr(start, i - start);
      const std::string where = "line " + std::to_string(line) + ": ";
      if (count == v.size()) return failure(where + "unexpected " + echo(token) + " after the 6 numbers of the pose");
      if (!parse_number(token, v[count])) return failure(where + "expected a number, got " + echo(token));
      if (!std::isfinite(v[count])) return failure(where + "the number " + echo(token) + " is not finite");
      ++count;
    }
  }
  if (count != v.size()) {
    return failure("line " + std::to_string(line) + ": expected 6 numbers (tx ty tz θux θuy θuz), got " +
                   std::to_string(count));
  }
  Pose<double> cMo = Pose<double>::Identity();
  cMo.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
  cMo.linear() = rotation_exp(Eigen::Vector3d(v[3], v[4], v[5]));
  // θ² overflows beyond about 1e154 rad, and the sine of infinity is NaN.
  if (!cMo.linear().allFinite()) return failure("line " + std::to_string(line) + ": the rotation θu is too large to be a rotation");
  PoseFileResult r;
  r.pose = cMo;
  return r;
}

PoseFileResult load_pose_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return failure(path + ": cannot read pose file");
  std::ostringstream text;
  text << in.rdbuf();
  PoseFileResult r = parse_pose_text(text.str());
  if (!r.pose) r.error = path + ": " + r.error;
  return r;
}

std::string to_pose_text(const Pose<double>& cMo) {
  const Eigen::Vector3d t = cMo.translation();
  const Eigen::Vector3d tu = theta_u(Eigen::Matrix3d(cMo.linear()));
  std::string out = "# cMo: tx ty tz (m), θux θuy θuz (rad)\n";
  for (const double value : {t.x(), t.y(), t.z(), tu.x(), tu.y(), tu.z()}) {
    std::array<char, 32> buffer{};
    const auto [end, ec] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
    out.append(buffer.data(), ec == std::errc() ? end : buffer.data());
    out += '\n';
  }
  return out;
}

std::string save_pose_file(const Pose<double>& cMo, const std::string& path) {
  std::ofstream out(path, std::ios::binary);
  if (!out) return path + ": cannot write pose file";
  out << to_pose_text(cMo);
  out.close();
  if (!out) return path + ": cannot write pose file";
  return {};
}

}  // namespace vservo::tracker
