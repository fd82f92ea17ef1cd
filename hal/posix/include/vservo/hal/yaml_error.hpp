// A YAML-subset file that cannot be read or used: what() is "FILE:LINE: FIELD: PROBLEM" (the line
// left out when unknown, the field when the syntax itself is wrong), and the parts are kept apart
// for a caller that words its own message (read_arm_parameters).
#pragma once

#include <stdexcept>
#include <string>
#include <utility>

namespace vservo::hal {

class YamlError : public std::runtime_error {
 public:
  YamlError(std::string source, int line, std::string field, std::string problem)
      : std::runtime_error(format(source, line, field, problem)),
        source_(std::move(source)),
        line_(line),
        field_(std::move(field)),
        problem_(std::move(problem)) {}

  const std::string& source() const { return source_; }
  int line() const { return line_; }  // 0 when unknown
  const std::string& field() const { return field_; }  // empty for a syntax error
  const std::string& problem() const { return problem_; }

 private:
  static std::string format(const std::string& source, int line, const std::string& field, const std::string& problem) {
    std::string text = source;
    if (line > 0) text += ":" + std::to_string(line);
    text += ": ";
    if (!field.empty()) text += field + ": ";
    return text + problem;
  }

  std::string source_;
  int line_;
  std::string field_;
  std::string problem_;
};

}  // namespace vservo::hal
