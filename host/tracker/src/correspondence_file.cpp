#include "vservo/tracker/correspondence_file.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <system_error>

namespace vservo::tracker {

namespace {

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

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

CorrespondenceFileResult failure(std::string message) {
  CorrespondenceFileResult r;
  r.error = std::move(message);
  return r;
}

}  // namespace

CorrespondenceFileResult parse_correspondences(std::string_view text) {
  CorrespondenceFileResult result;
  int number = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t newline = text.find('\n', pos);
    std::string_view line = text.substr(pos, newline == std::string_view::npos ? std::string_view::npos : newline - pos);
    pos = newline == std::string_view::npos ? text.size() : newline + 1;
    ++number;
    line = line.substr(0, line.find('#'));

    std::array<double, 5> v{};
    std::size_t count = 0;
    std::size_t i = 0;
    const std::string where = "line " + std::to_string(number) + ": ";
    while (i < line.size()) {
      if (is_blank(line[i])) {
        ++i;
        continue;
      }
      const std::size_t start = i;
      while (i < line.size() && !is_blank(line[i])) ++i;
      const std::string_view token = line.substr(start, i - start);
      if (count == v.size()) return failure(where + "unexpected " + echo(token) + " after 'X Y Z u v'");
      if (!parse_number(token, v[count])) return failure(where + "expected a number, got " + echo(token));
      if (!std::isfinite(v[count])) return failure(where + "the number " + echo(token) + " is not finite");
      ++count;
    }
    if (count == 0) continue;
    if (count != v.size()) return failure(where + "expected 5 numbers 'X Y Z u v', got " + std::to_string(count));
    result.correspondences.push_back({Eigen::Vector3d(v[0], v[1], v[2]), Eigen::Vector2d(v[3], v[4])});
  }
  if (result.correspondences.empty()) return failure("no correspondences");
  return result;
}

CorrespondenceFileResult load_correspondence_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return failure(path + ": cannot read correspondence file");
  std::ostringstream text;
  text << in.rdbuf();
  CorrespondenceFileResult r = parse_correspondences(text.str());
  if (!r.ok()) r.error = path + ": " + r.error;
  return r;
}

}  // namespace vservo::tracker
