// Checked access to the fields of one mapping of a YAML-subset file (yaml_document.hpp): each read
// converts and range-checks a value and, when it cannot, throws a YamlError naming the file, the
// line and the field by its full path ("arm.home_deg", "joints[2].alpha_deg", "home_deg[4]"); the
// reader remembers which keys were read so that finish() refuses the others (typos). Numbers are
// YAML's: decimal, with an optional exponent; .inf and .nan are read and refused as not finite. A
// quoted value is a string, never a number.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <set>
#include <string>
#include <vector>

#include "vservo/hal/yaml_error.hpp"
#include "vservo/hal/yaml_node.hpp"

namespace vservo::hal {

class YamlFieldReader {
 public:
  // `node` must be a mapping, or nullptr for an absent one (every optional field then takes its
  // default). `path` is the mapping's own field path, empty at the top; `source` the file. The node
  // must outlive the reader.
  YamlFieldReader(const YamlNode* node, std::string path, std::string source);

  bool has(const std::string& key) const;
  // A nested mapping (an absent reader when the key is absent).
  YamlFieldReader child(const std::string& key);
  // The mappings of a sequence, each named key[i]; between min_count and max_count of them, none
  // when absent.
  std::vector<YamlFieldReader> mappings(const std::string& key, std::size_t min_count, std::size_t max_count);

  double number(const std::string& key, double fallback, double min, double max);
  double required_number(const std::string& key, double min, double max);
  long integer(const std::string& key, long fallback, long min, long max);
  bool boolean(const std::string& key, bool fallback);
  std::string text(const std::string& key, const std::string& fallback);
  std::string required_text(const std::string& key);
  // One of `choices`; returns its index.
  std::size_t choice(const std::string& key, std::size_t fallback, const std::vector<std::string>& choices);
  // A sequence of between min_count and max_count numbers, each in [min, max]; empty when absent.
  std::vector<double> number_list(const std::string& key, std::size_t min_count, std::size_t max_count, double min,
                                  double max);
  template <std::size_t N>
  std::array<double, N> numbers(const std::string& key, const std::array<double, N>& fallback, double min, double max) {
    std::array<double, N> out = fallback;
    const std::vector<double> values = number_list(key, N, N, min, max);
    if (!values.empty()) std::copy(values.begin(), values.end(), out.begin());
    return out;
  }
  template <std::size_t N>
  std::array<double, N> required_numbers(const std::string& key, double min, double max) {
    require(key);
    return numbers<N>(key, std::array<double, N>{}, min, max);
  }

  // Throws for the first key of the mapping that was never read.
  void finish() const;
  // Throws when `key` is absent.
  void require(const std::string& key) const;

  // Throws a YamlError for `key` at its line (the mapping's when the key is absent).
  [[noreturn]] void fail(const std::string& key, const std::string& problem) const;
  // Throws a YamlError for item `index` of the sequence `key` ("key[index]"), at the item's line.
  [[noreturn]] void fail(const std::string& key, std::size_t index, const std::string& problem) const;
  std::string field(const std::string& key) const;
  const std::string& source() const { return source_; }

 private:
  // The key's value, marked as read; nullptr when absent. A key without a value is an error.
  const YamlNode* lookup(const std::string& key);
  double number_at(const YamlNode& n, const std::string& name, double min, double max) const;

  const YamlNode* node_;
  std::string path_;
  std::string source_;
  std::set<std::string> read_;
};

// Parses a number scalar as YAML writes it; false when the text is no number. .inf, -.inf and .nan
// (any capitalisation YAML allows) give the non-finite values.
bool parse_yaml_number(const std::string& text, double& out);

}  // namespace vservo::hal
