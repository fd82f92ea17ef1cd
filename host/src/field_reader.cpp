#include "vservo/host/field_reader.hpp"

#include <cmath>
#include <sstream>


namespace vservo {

FieldReader::FieldReader(const cv::FileNode& node, std::string path, std::string file)
    : node_(node), path_(std::move(path)), file_(std::move(file)) {
  if (!node_.empty() && !node_.isNone() && !node_.isMap()) {
    throw SettingsError(file_ + ": " + (path_.empty() ? std::string("top level") : path_) + ": must be a mapping");
  }
}

std::string FieldReader::field(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

void FieldReader::fail(const std::string& key, const std::string& problem) const {
  throw SettingsError(file_ + ": " + field(key) + ": " + problem);
}

bool FieldReader::has(const std::string& key) const {
  if (node_.empty() || node_.isNone()) return false;
  const cv::FileNode n = node_[key];
  return !n.empty() && !n.isNone();
}

cv::FileNode FieldReader::lookup(const std::string& key) {
  read_.insert(key);
  if (!has(key)) return {};
  return node_[key];
}

cv::FileNode FieldReader::node(const std::string& key) { return lookup(key); }

FieldReader FieldReader::child(const std::string& key) {
  const cv::FileNode n = lookup(key);
  if (!n.empty() && !n.isMap()) fail(key, "must be a mapping");
  return FieldReader(n, field(key), file_);
}

namespace {
std::string to_text(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}
}  // namespace

double FieldReader::number(const std::string& key, double fallback, double min, double max) {
  const cv::FileNode n = lookup(key);
  if (n.empty()) return fallback;
  if (!n.isReal() && !n.isInt()) fail(key, "must be a number");
  const double v = n.real();
  if (!std::isfinite(v)) fail(key, "must be finite");
  if (v < min || v > max) fail(key, "must be in [" + to_text(min) + ", " + to_text(max) + "], got " + to_text(v));
  return v;
}

int FieldReader::integer(const std::string& key, int fallback, int min, int max) {
  const cv::FileNode n = lookup(key);
  if (n.empty()) return fallback;
  if (!n.isInt()) fail(key, "must be an integer");
  const int v = static_cast<int>(n);
  if (v < min || v > max) {
    fail(key, "must be in [" + std::to_string(min) + ", " + std::to_string(max) + "], got " + std::to_string(v));
  }
  return v;
}

bool FieldReader::boolean(const std::string& key, bool fallback) {
  const cv::FileNode n = lookup(key);
  if (n.empty()) return fallback;
  // cv::FileStorage reads YAML true/false as strings; 0 and 1 are accepted too.
  if (n.isInt()) {
    const int v = static_cast<int>(n);
    if (v == 0 || v == 1) return v == 1;
  }
  if (n.isString()) {
    const std::string v = n.string();
    if (v == "true") return true;
    if (v == "false") return false;
  }
  fail(key, "must be true or false");
}

std::string FieldReader::text(const std::string& key, const std::string& fallback) {
  const cv::FileNode n = lookup(key);
  if (n.empty()) return fallback;
  if (!n.isString()) fail(key, "must be a string");
  return n.string();
}

int FieldReader::choice(const std::string& key, int fallback, const std::vector<std::string>& choices) {
  const cv::FileNode n = lookup(key);
  if (n.empty()) return fallback;
  const std::string v = n.isString() ? n.string() : std::string();
  for (std::size_t k = 0; k < choices.size(); ++k) {
    if (choices[k] == v) return static_cast<int>(k);
  }
  std::string list;
  for (const std::string& c : choices) list += (list.empty() ? "" : ", ") + c;
  fail(key, "must be one of " + list + (v.empty() ? std::string() : ", got " + v));
}

std::vector<double> FieldReader::number_list(const std::string& key, std::size_t min_count, std::size_t max_count) {
  const cv::FileNode n = lookup(key);
  if (n.empty()) return {};
  if (!n.isSeq()) fail(key, "must be a sequence of numbers");
  std::vector<double> out;
  for (const cv::FileNode& item : n) {
    if (!item.isReal() && !item.isInt()) fail(key, "must be a sequence of numbers");
    const double v = item.real();
    if (!std::isfinite(v)) fail(key, "must hold finite numbers");
    out.push_back(v);
  }
  if (out.size() < min_count || out.size() > max_count) {
    const std::string want = min_count == max_count ? std::to_string(min_count)
                                                     : std::to_string(min_count) + " to " + std::to_string(max_count);
    fail(key, "must hold " + want + " numbers, got " + std::to_string(out.size()));
  }
  return out;
}

void FieldReader::finish() const {
  if (node_.empty() || node_.isNone()) return;
  for (const std::string& key : node_.keys()) {
    if (read_.count(key) == 0) throw SettingsError(file_ + ": " + field(key) + ": unknown field");
  }
}

}  // namespace vservo
