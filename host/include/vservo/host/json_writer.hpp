// A minimal streaming JSON writer for the tools' machine-readable output: objects, arrays,
// strings, numbers printed with round-trip precision (17 significant digits), no allocation
// beyond the output stream. Non-finite numbers are written as null (JSON has no NaN).
#pragma once

#include <ostream>
#include <string_view>
#include <vector>

namespace vservo {

class JsonWriter {
 public:
  explicit JsonWriter(std::ostream& out) : out_(out) {}

  JsonWriter& begin_object();
  JsonWriter& end_object();
  JsonWriter& begin_array();
  JsonWriter& end_array();
  JsonWriter& key(std::string_view name);
  JsonWriter& value(double number);
  JsonWriter& value(long long number);
  JsonWriter& value(int number) { return value(static_cast<long long>(number)); }
  JsonWriter& value(bool flag);
  JsonWriter& value(std::string_view text);
  JsonWriter& value(const char* text) { return value(std::string_view(text)); }

 private:
  void separate();
  void write_string(std::string_view text);

  std::ostream& out_;
  std::vector<bool> first_in_scope_{true};
  bool after_key_ = false;
};

}  // namespace vservo
