#include "vservo/hal/argument_reader.hpp"

#include <cmath>
#include <cstdlib>

#include "vservo/hal/tool_main.hpp"

namespace vservo::hal {

std::string ArgumentReader::value(const std::string& option) {
  if (done()) throw UsageError{option + " needs a value"};
  return next();
}

long ArgumentReader::integer(const std::string& option, long low, long high) {
  const std::string text = value(option);
  char* end = nullptr;
  const long n = std::strtol(text.c_str(), &end, 10);
  if (end == text.c_str() || *end != '\0' || n < low || n > high) {
    throw UsageError{option + ": expected an integer in " + std::to_string(low) + ".." + std::to_string(high) +
                     ", got '" + text + "'"};
  }
  return n;
}

double ArgumentReader::number(const std::string& option, double low, double high) {
  const std::string text = value(option);
  char* end = nullptr;
  const double x = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0' || !std::isfinite(x) || !(x > low) || x > high) {
    throw UsageError{option + ": expected a number in (" + std::to_string(low) + ", " + std::to_string(high) +
                     "], got '" + text + "'"};
  }
  return x;
}

}  // namespace vservo::hal
