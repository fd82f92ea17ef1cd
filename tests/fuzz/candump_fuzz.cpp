// libFuzzer target of the candump log reader (hal/candump): the fuzzed bytes as a log file, read by
// read_candump_log, and each of their lines parsed by parse_candump_line. Asserted (abort
// otherwise): a log either reads whole — every frame a classic standard frame — or fails with an
// error, no frames and a line number within the file; a line that parses is a classic standard
// frame with the line's own timestamp, whose formatted line (format_candump_line) parses back to the same frame,
// timestamp and interface. Built with clang by scripts/fuzz.sh (the CTest test candump_fuzz runs it for 30 s).
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "check.hpp"
#include "input_file.hpp"
#include "vservo/hal/candump_log.hpp"

namespace {

using namespace vservo;

using vservo::fuzz::check;

bool classic(const protocol::CanFrame& frame) {
  return frame.id <= protocol::kMaxStandardId && frame.length <= protocol::kMaxClassicLength;
}

void check_line(const std::string& line) {
  const hal::CandumpLine parsed = hal::parse_candump_line(line);
  if (!parsed.ok) {
    check(!parsed.error.empty());
    return;
  }
  check(parsed.error.empty() && classic(parsed.frame.frame) && !parsed.interface.empty());
  // The timestamp is the one written: its seconds are the line's digits (no wrapping of a number
  // too large for 64 bits of microseconds).
  std::string seconds = line.substr(1, line.find('.') - 1);
  seconds.erase(0, std::min(seconds.find_first_not_of('0'), seconds.size()));
  check(std::to_string(parsed.frame.timestamp_us / 1000000U) == (seconds.empty() ? "0" : seconds));
  const hal::CandumpLine again = hal::parse_candump_line(hal::format_candump_line(parsed.frame, parsed.interface));
  check(again.ok);
  check(again.frame.frame == parsed.frame.frame);
  check(again.frame.timestamp_us == parsed.frame.timestamp_us);
  check(again.interface == parsed.interface);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static fuzz::InputFile file(".log");
  const hal::CandumpLog log = hal::read_candump_log(file.write(data, size));
  const std::string text(data, data + size);
  const auto lines = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) + 1U;
  if (log.ok()) {
    for (const hal::ReceivedFrame& f : log.frames) check(classic(f.frame));
    check(log.error_line == 0);
  } else {
    check(log.frames.empty());
    check(log.error_line >= 0 && static_cast<std::size_t>(log.error_line) <= lines);
  }
  std::size_t begin = 0;
  while (begin <= text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    if (end - begin <= 256) check_line(text.substr(begin, end - begin));
    begin = end + 1;
  }
  return 0;
}
