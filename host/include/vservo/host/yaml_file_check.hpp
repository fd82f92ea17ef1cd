// A YAML file checked before cv::FileStorage reads it. OpenCV 4.6's parser recurses once per level
// of flow nesting ('[' and '{') with no limit: a file nested some hundred thousand levels deep
// overflows the stack (a crash, not an error); and it reads an integer literal beyond int's range
// wrapped (4294967326 iterations as 30), silently. This scan is iterative and bounded: a regular
// file (not a directory, device or FIFO), at most kMaxYamlFileBytes, flow collections nested at
// most kMaxYamlFlowDepth deep (settings files here nest three or four), every integer literal
// within a 32-bit int, its first line of content not indented and no control character but tab,
// line feed and carriage return (OpenCV's parser loops forever on some indented starts, and on
// some files with a NUL byte).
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

struct YamlFileCheck {
  bool ok = false;
  std::string error;  // why not, naming the file (and the line, for nesting)
};

YamlFileCheck check_yaml_file(const std::string& path);

}  // namespace vservo
