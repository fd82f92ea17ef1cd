#include "vservo/hal/yaml_field_reader.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <system_error>
#include <utility>

namespace vservo::hal {
namespace {

std::string to_text(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

bool is_digit(char c) { return c >= '0' && c <= '9'; }

// [+-]? (digits [. digits?] | . digits) ([eE] [+-]? digits)?, the whole text.
bool is_decimal(const std::string& s) {
  std::size_t k = 0;
  if (k < s.size() && (s[k] == '+' || s[k] == '-')) ++k;
  std::size_t digits = 0;
  for (; k < s.size() && is_digit(s[k]); ++k) ++digits;
  if (k < s.size() && s[k] == '.') {
    ++k;
    for (; k < s.size() && is_digit(s[k]); ++k) ++digits;
  }
  if (digits == 0) return false;
  if (k < s.size() && (s[k] == 'e' || s[k] == 'E')) {
    ++k;
    if (k < s.size() && (s[k] == '+' || s[k] == '-')) ++k;
    std::size_t exponent = 0;
    for (; k < s.size() && is_digit(s[k]); ++k) ++exponent;
    if (exponent == 0) return false;
  }
  return k == s.size();
}

bool is_integer_text(const std::string& s) {
  std::size_t k = 0;
  if (k < s.size() && (s[k] == '+' || s[k] == '-')) ++k;
  if (k == s.size()) return false;
  for (; k < s.size(); ++k) {
    if (!is_digit(s[k])) return false;
  }
  return true;
}

std::string describe(const YamlNode& n) {
  switch (n.kind()) {
    case YamlNode::Kind::null: return "nothing";
    case YamlNode::Kind::scalar: return n.quoted() ? "the string \"" + n.text() + "\"" : "'" + n.text() + "'";
    case YamlNode::Kind::sequence: return "a sequence";
    case YamlNode::Kind::mapping: return "a mapping";
  }
  return "?";
}

}  // namespace

bool parse_yaml_number(const std::string& text, double& out) {
  const std::string body = !text.empty() && (text[0] == '+' || text[0] == '-') ? text.substr(1) : text;
  const bool negative = !text.empty() && text[0] == '-';
  if (body == ".inf" || body == ".Inf" || body == ".INF") {
    out = negative ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
    return true;
  }
  if (text == ".nan" || text == ".NaN" || text == ".NAN") {
    out = std::numeric_limits<double>::quiet_NaN();
    return true;
  }
  if (!is_decimal(text)) return false;
  // from_chars takes no '+'; it is locale-independent, unlike strtod.
  const char* first = text.data() + (text[0] == '+' ? 1 : 0);
  const char* last = text.data() + text.size();
  const std::from_chars_result r = std::from_chars(first, last, out);
  if (r.ec == std::errc::result_out_of_range) {
    // Too large a magnitude is infinite (refused as such); too small underflows to zero.
    out = std::fabs(std::strtod(std::string(first, last).c_str(), nullptr)) > 1.0
              ? (negative ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity())
              : 0.0;
    return true;
  }
  return r.ec == std::errc() && r.ptr == last;
}

YamlFieldReader::YamlFieldReader(const YamlNode* node, std::string path, std::string source)
    : node_(node), path_(std::move(path)), source_(std::move(source)) {
  if (node_ != nullptr && !node_->is_mapping()) {
    throw YamlError(source_, node_->line(), path_.empty() ? std::string("top level") : path_,
                    "must be a mapping of fields, got " + describe(*node_));
  }
}

std::string YamlFieldReader::field(const std::string& key) const {
  if (path_.empty()) return key;
  return key.empty() || key[0] == '[' ? path_ + key : path_ + "." + key;
}

void YamlFieldReader::fail(const std::string& key, const std::string& problem) const {
  int line = 0;
  if (node_ != nullptr) {
    line = node_->key_line(key);
    if (line == 0) line = node_->line();
  }
  throw YamlError(source_, line, field(key), problem);
}

void YamlFieldReader::fail(const std::string& key, std::size_t index, const std::string& problem) const {
  const YamlNode* n = node_ != nullptr ? node_->find(key) : nullptr;
  if (n == nullptr || !n->is_sequence() || index >= n->size()) fail(key, problem);
  throw YamlError(source_, n->children()[index].line(), field(key) + "[" + std::to_string(index) + "]", problem);
}

bool YamlFieldReader::has(const std::string& key) const { return node_ != nullptr && node_->find(key) != nullptr; }

const YamlNode* YamlFieldReader::lookup(const std::string& key) {
  read_.insert(key);
  if (node_ == nullptr) return nullptr;
  const YamlNode* n = node_->find(key);
  if (n != nullptr && n->is_null()) fail(key, "has no value");
  return n;
}

void YamlFieldReader::require(const std::string& key) const {
  if (!has(key)) fail(key, "missing");
}

YamlFieldReader YamlFieldReader::child(const std::string& key) {
  const YamlNode* n = lookup(key);
  if (n != nullptr && !n->is_mapping()) fail(key, "must be a mapping, got " + describe(*n));
  return YamlFieldReader(n, field(key), source_);
}

std::vector<YamlFieldReader> YamlFieldReader::mappings(const std::string& key, std::size_t min_count,
                                                       std::size_t max_count) {
  const YamlNode* n = lookup(key);
  std::vector<YamlFieldReader> out;
  if (n == nullptr) return out;
  if (!n->is_sequence()) fail(key, "must be a sequence of mappings, got " + describe(*n));
  if (n->size() < min_count || n->size() > max_count) {
    const std::string want = min_count == max_count ? std::to_string(min_count)
                                                     : std::to_string(min_count) + " to " + std::to_string(max_count);
    fail(key, "has " + std::to_string(n->size()) + " items, wants " + want);
  }
  for (std::size_t i = 0; i < n->size(); ++i) {
    const YamlNode& item = n->children()[i];
    const std::string name = field(key) + "[" + std::to_string(i) + "]";
    if (!item.is_mapping()) throw YamlError(source_, item.line(), name, "must be a mapping, got " + describe(item));
    out.emplace_back(&item, name, source_);
  }
  return out;
}

double YamlFieldReader::number_at(const YamlNode& n, const std::string& name, double min, double max) const {
  double v = 0.0;
  if (!n.is_scalar() || n.quoted() || !parse_yaml_number(n.text(), v)) {
    throw YamlError(source_, n.line(), name, "must be a number, got " + describe(n));
  }
  if (!std::isfinite(v)) throw YamlError(source_, n.line(), name, "must be finite, got " + n.text());
  if (v < min || v > max) {
    throw YamlError(source_, n.line(), name, "must be in [" + to_text(min) + ", " + to_text(max) + "], got " + n.text());
  }
  return v;
}

double YamlFieldReader::number(const std::string& key, double fallback, double min, double max) {
  const YamlNode* n = lookup(key);
  if (n == nullptr) return fallback;
  return number_at(*n, field(key), min, max);
}

double YamlFieldReader::required_number(const std::string& key, double min, double max) {
  require(key);
  return number(key, 0.0, min, max);
}

long YamlFieldReader::integer(const std::string& key, long fallback, long min, long max) {
  const YamlNode* n = lookup(key);
  if (n == nullptr) return fallback;
  if (!n->is_scalar() || n->quoted() || !is_integer_text(n->text())) {
    fail(key, "must be an integer, got " + describe(*n));
  }
  const std::string& s = n->text();
  long v = 0;
  const char* first = s.data() + (s[0] == '+' ? 1 : 0);
  const std::from_chars_result r = std::from_chars(first, s.data() + s.size(), v);
  if (r.ec == std::errc::result_out_of_range || (r.ec == std::errc() && (v < min || v > max))) {
    fail(key, "must be an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "], got " + s);
  }
  if (r.ec != std::errc()) fail(key, "must be an integer, got " + describe(*n));
  return v;
}

bool YamlFieldReader::boolean(const std::string& key, bool fallback) {
  const YamlNode* n = lookup(key);
  if (n == nullptr) return fallback;
  if (n->is_scalar() && !n->quoted()) {
    if (n->text() == "true") return true;
    if (n->text() == "false") return false;
  }
  fail(key, "must be true or false, got " + describe(*n));
}

std::string YamlFieldReader::text(const std::string& key, const std::string& fallback) {
  const YamlNode* n = lookup(key);
  if (n == nullptr) return fallback;
  if (!n->is_scalar()) fail(key, "must be a string, got " + describe(*n));
  return n->text();
}

std::string YamlFieldReader::required_text(const std::string& key) {
  require(key);
  return text(key, std::string());
}

std::size_t YamlFieldReader::choice(const std::string& key, std::size_t fallback, const std::vector<std::string>& choices) {
  const YamlNode* n = lookup(key);
  if (n == nullptr) return fallback;
  if (n->is_scalar()) {
    for (std::size_t k = 0; k < choices.size(); ++k) {
      if (choices[k] == n->text()) return k;
    }
  }
  std::string list;
  for (const std::string& c : choices) list += (list.empty() ? "" : ", ") + c;
  fail(key, "must be one of " + list + ", got " + describe(*n));
}

std::vector<double> YamlFieldReader::number_list(const std::string& key, std::size_t min_count, std::size_t max_count,
                                                 double min, double max) {
  const YamlNode* n = lookup(key);
  if (n == nullptr) return {};
  if (!n->is_sequence()) fail(key, "must be a sequence of numbers, got " + describe(*n));
  if (n->size() < min_count || n->size() > max_count) {
    const std::string want = min_count == max_count ? std::to_string(min_count)
                                                     : std::to_string(min_count) + " to " + std::to_string(max_count);
    fail(key, "has " + std::to_string(n->size()) + " values, wants " + want);
  }
  std::vector<double> out;
  for (std::size_t i = 0; i < n->size(); ++i) {
    out.push_back(number_at(n->children()[i], field(key) + "[" + std::to_string(i) + "]", min, max));
  }
  return out;
}

void YamlFieldReader::finish() const {
  if (node_ == nullptr) return;
  for (const std::string& key : node_->keys()) {
    if (read_.count(key) == 0) fail(key, "unknown field");
  }
}

}  // namespace vservo::hal
