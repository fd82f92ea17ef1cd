#include "vservo/tracker/correspondence_file.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <system_error>

#include "vservo/tracker/text_fields.hpp"

namespace vservo::tracker {

namespace {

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
      if (count == v.size()) return failure(where + "unexpected " + quoted_excerpt(token) + " after 'X Y Z u v'");
      if (!parse_number(token, v[count])) return failure(where + "expected a number, got " + quoted_excerpt(token));
      if (!std::isfinite(v[count])) return failure(where + "the number " + quoted_excerpt(token) + " is not finite");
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
