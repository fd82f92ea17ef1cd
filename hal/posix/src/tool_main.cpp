#include "vservo/hal/tool_main.hpp"

#include <cstdio>

namespace vservo::hal {

int report_usage_error(const char* name, const UsageError& e) {
  std::fprintf(stderr, "%s: %s (see --help)\n", name, e.what());
  return 2;
}

int report_data_error(const char* name, const std::string& message) {
  std::fprintf(stderr, "%s: %s\n", name, message.c_str());
  return 1;
}

}  // namespace vservo::hal
