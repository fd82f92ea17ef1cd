// Checked access to the fields of one YAML mapping of a settings file (a tracker's settings, a
// simulation scenario): each read names the field by its full path ("controller.gain_at_zero") in
// the error, and the reader remembers which keys were read so that finish() can refuse the ones
// nobody asked for (typos).
#pragma once

#include <array>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/persistence.hpp>

namespace vservo {

// A settings file that cannot be used. what() reads "FILE: FIELD: problem", e.g.
// "a.yaml: controller.gain_at_zero: must be > 0, got -1".
class SettingsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class FieldReader {
 public:
  // `node` must be a mapping (or none: every field then takes its default).
  FieldReader(const cv::FileNode& node, std::string path, std::string file);

  bool has(const std::string& key) const;
  FieldReader child(const std::string& key);  // a nested mapping (none when absent)
  cv::FileNode node(const std::string& key);  // a raw node, for sequences of mappings

  double number(const std::string& key, double fallback, double min, double max);
  int integer(const std::string& key, int fallback, int min, int max);
  bool boolean(const std::string& key, bool fallback);
  std::string text(const std::string& key, const std::string& fallback);
  // One of `choices`; returns its index.
  int choice(const std::string& key, int fallback, const std::vector<std::string>& choices);
  // A sequence of exactly N numbers.
  template <std::size_t N>
  std::array<double, N> numbers(const std::string& key, const std::array<double, N>& fallback) {
    std::array<double, N> out = fallback;
    const std::vector<double> values = number_list(key, N, N);
    if (!values.empty()) std::copy(values.begin(), values.end(), out.begin());
    return out;
  }
  // A sequence of between min_count and max_count numbers (empty when absent).
  std::vector<double> number_list(const std::string& key, std::size_t min_count, std::size_t max_count);

  // Throws SettingsError for every key of the mapping that was never read.
  void finish() const;

  [[noreturn]] void fail(const std::string& key, const std::string& problem) const;
  std::string field(const std::string& key) const;

 private:
  cv::FileNode lookup(const std::string& key);

  cv::FileNode node_;
  std::string path_;
  std::string file_;
  std::set<std::string> read_;
};

}  // namespace vservo
