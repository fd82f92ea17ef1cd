// The shared shape of vservo's command-line tools: errors as two exception types caught in one
// place, each reported as one line "TOOL: message" — usage errors exit 2 (with a pointer to
// --help), bad data, files or anything else exits 1. The command-line side of a process, shared by
// the controller's Linux port and the host tools (as ArduPilot's SITL HAL reads its command line).
#pragma once

#include <stdexcept>
#include <string>

namespace vservo::hal {

// A bad command line: unknown option, missing or malformed value.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Input the tool cannot use: unreadable file, malformed content, an impossible computation.
struct DataError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

int report_usage_error(const char* name, const UsageError& e);
int report_data_error(const char* name, const std::string& message);

// Runs body() and turns what it throws into the tool's one-line error and exit status.
template <typename Body>
int run_tool(const char* name, Body body) {
  try {
    return body();
  } catch (const UsageError& e) {
    return report_usage_error(name, e);
  } catch (const DataError& e) {
    return report_data_error(name, e.what());
  } catch (const std::exception& e) {
    return report_data_error(name, e.what());
  }
}

}  // namespace vservo::hal
