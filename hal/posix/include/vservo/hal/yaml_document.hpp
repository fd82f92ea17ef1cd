// The YAML subset vservo's configuration files use (hal/simulated_arm/viper850.yaml,
// scenarios/*.yaml, firmware/ports/linux/sitl.yaml), read without OpenCV so that a firmware port's
// composition root can read its own files:
// - an optional "%YAML:1.0" directive and one "---" document start, "#" comments;
// - block mappings by indentation ("key: value", keys plain or quoted), block sequences ("- item",
//   "- key: value" starting a mapping, "- { ... }"), at a deeper indentation or, for a sequence
//   under a key, at the key's own;
// - scalars plain, 'single' ('' is a quote) or "double" quoted (\\ \" \/ \n \t \r \0 escapes), on
//   one line;
// - flow sequences [1, 2, 3] and flow mappings { a: 1, b: 2 }, nested, over several lines if need be.
// Not: anchors, aliases, tags, block scalars (| >), multi-line plain or quoted scalars, several
// documents. Anything else is refused with its line: tabs, bad indentation, unterminated brackets
// or quotes, duplicate keys. Bounded: the file at most kMaxYamlBytes, nesting at most
// kMaxYamlDepth levels (an error, not a stack overflow, on deeper input).
#pragma once

#include <cstddef>
#include <string>

#include "vservo/hal/yaml_error.hpp"
#include "vservo/hal/yaml_node.hpp"

namespace vservo::hal {

inline constexpr std::size_t kMaxYamlBytes = 1U << 20;
inline constexpr int kMaxYamlDepth = 32;

// Parses `text`; `source` names it in errors (a file's path). The root of an empty document is a
// null node. Throws YamlError.
YamlNode parse_yaml(const std::string& text, const std::string& source);

// Reads and parses a file; throws YamlError naming the path when it cannot be read, is larger than
// kMaxYamlBytes or is malformed.
YamlNode read_yaml_file(const std::string& path);

}  // namespace vservo::hal
