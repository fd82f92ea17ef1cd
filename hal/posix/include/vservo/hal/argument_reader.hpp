// The shared shape of the tools' command lines (vs-sim, vs-controller, vs-tracker): arguments read
// one by one, an option's value taken and range-checked where the option is named, and every
// mistake a UsageError that names the option and what was expected (tool_main turns it into exit 2).
#pragma once

#include <string>

namespace vservo::hal {

class ArgumentReader {
 public:
  ArgumentReader(int argc, char** argv) : argc_(argc), argv_(argv) {}

  bool done() const { return next_ >= argc_; }
  // The next argument (an option or a positional one).
  std::string next() { return argv_[next_++]; }
  // The value that follows `option`.
  std::string value(const std::string& option);
  // An integer value in [low, high].
  long integer(const std::string& option, long low, long high);
  // A number in (low, high]: seconds, rates, anything that must be positive when low is 0.
  double number(const std::string& option, double low, double high);

 private:
  int argc_;
  char** argv_;
  int next_ = 1;
};

}  // namespace vservo::hal
