#include "vservo/host/yaml_file_check.hpp"

#include <filesystem>
#include <fstream>
#include <system_error>

namespace vservo {

namespace {

YamlFileCheck refused(std::string why) { return {false, std::move(why)}; }

// The deepest flow nesting of `text`, or the line where it first exceeds the limit (0 if never).
// Brackets in quoted scalars and in comments do not count.
int line_too_deep(const std::string& text) {
  int depth = 0;
  int line = 1;
  char quote = 0;  // ' or " while inside a quoted scalar
  bool comment = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      comment = false;
      continue;
    }
    if (comment) continue;
    if (quote != 0) {
      if (quote == '"' && c == '\\') ++i;  // an escaped character
      else if (c == quote) quote = 0;
      continue;
    }
    if (c == '"' || c == '\'') quote = c;
    else if (c == '#') comment = true;
    else if (c == '[' || c == '{') {
      if (++depth > kMaxYamlFlowDepth) return line;
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return 0;
}

}  // namespace

YamlFileCheck check_yaml_file(const std::string& path) {
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(path, error);
  if (error || !std::filesystem::exists(status)) return refused(path + ": no such file");
  if (!std::filesystem::is_regular_file(status)) return refused(path + ": not a regular file");
  const std::uintmax_t size = std::filesystem::file_size(path, error);
  if (error) return refused(path + ": cannot read its size");
  if (size > kMaxYamlFileBytes) {
    return refused(path + ": " + std::to_string(size) + " bytes, more than a settings file's " +
                   std::to_string(kMaxYamlFileBytes));
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) return refused(path + ": cannot open");
  std::string text(static_cast<std::size_t>(size), '\0');
  if (!in.read(text.data(), static_cast<std::streamsize>(size))) return refused(path + ": cannot read");
  if (const int line = line_too_deep(text); line != 0) {
    return refused(path + ":" + std::to_string(line) + ": collections nested deeper than " +
                   std::to_string(kMaxYamlFlowDepth) + " levels");
  }
  return {true, ""};
}

}  // namespace vservo
