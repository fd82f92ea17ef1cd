// A YAML file checked before cv::FileStorage reads it. OpenCV 4.6's parser recurses once per level
// of flow nesting ('[' and '{') with no limit: a file nested some hundred thousand levels deep
// overflows the stack (a crash, not an error); and it reads an integer literal beyond int's range
// wrapped (4294967326 iterations as 30), silently. This scan is iterative and bounded: a regular
// file (not a directory, device or FIFO), at most kMaxYamlFileBytes, flow collections nested at
// most kMaxYamlFlowDepth deep (settings files here nest three or four), every integer literal
// within a 32-bit int, one document (directives only before it, one "---" alone on its line, no
// "..."), its first line of content not indented and no control character but tab, line feed and
// carriage return (OpenCV's parser loops forever on some files that break each of the last three).
// These rules narrow what OpenCV is given to what settings files are, with a message naming the
// line; they cannot prove its parser ends on every such text, so the check then parses the file
// in a child process given kYamlParseSeconds, and refuses a file whose parse does not end or
// crashes. The fuzzers of the file readers build it with VSERVO_YAML_CHECK_RULES_ONLY: a fork per
// input would cut their rate twentyfold, and a parse that does not end is then a libFuzzer timeout,
// a gap in the rules to close (docs/fuzzing.md).
// What the check cannot foresee, the readers catch: opening a malformed file throws cv::Exception,
// and on some files std::length_error too ("%YAML:1.0\na:\n f:2\n :", a string OpenCV computes of
// negative length), so the readers that open a cv::FileStorage catch std::exception to give their
// own error type.
#pragma once

#include <cstddef>
#include <string>

namespace vservo {

inline constexpr std::size_t kMaxYamlFileBytes = std::size_t{4} << 20U;  // 4 MiB
inline constexpr int kMaxYamlFlowDepth = 64;
inline constexpr unsigned kYamlParseSeconds = 3;  // settings files parse in milliseconds

struct YamlFileCheck {
  bool ok = false;
  std::string error;  // why not, naming the file (and the line, for nesting)
};

YamlFileCheck check_yaml_file(const std::string& path);

// Runs `parse` on the file `path` in a child process given `seconds`: empty when it returned, else
// why not (it did not finish, or the child died of a signal). Empty too when no child can be made:
// the check's rules then stand alone. check_yaml_file's last step, with cv::FileStorage as `parse`.
std::string bounded_parse_problem(const std::string& path, void (*parse)(const std::string&), unsigned seconds);

}  // namespace vservo
