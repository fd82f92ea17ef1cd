#include "vservo/hal/candump_log.hpp"

#include <cctype>
#include <cinttypes>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <istream>
#include <system_error>

namespace vservo::hal {

namespace {

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

CandumpLine failure(std::string why) {
  CandumpLine out;
  out.error = std::move(why);
  return out;
}

}  // namespace

std::string format_candump_line(const ReceivedFrame& frame, const std::string& interface) {
  char head[64];
  std::snprintf(head, sizeof head, "(%" PRIu64 ".%06" PRIu64 ") ", frame.timestamp_us / 1000000U,
                frame.timestamp_us % 1000000U);
  std::string line = head + interface;
  char id[8];
  std::snprintf(id, sizeof id, " %03X#", static_cast<unsigned>(frame.frame.id));
  line += id;
  for (std::uint8_t k = 0; k < frame.frame.length && k < protocol::kMaxClassicLength; ++k) {
    char byte[3];
    std::snprintf(byte, sizeof byte, "%02X", static_cast<unsigned>(frame.frame.data[k]));
    line += byte;
  }
  return line;
}

CandumpLine parse_candump_line(const std::string& line) {
  // (seconds.micros)
  if (line.size() < 3 || line[0] != '(') return failure("expected '(' and a timestamp");
  const std::size_t close = line.find(')');
  const std::size_t dot = line.find('.');
  if (close == std::string::npos || dot == std::string::npos || dot > close)
    return failure("timestamp not seconds.microseconds");
  // Microseconds on 64 bits: a larger timestamp would wrap to an arbitrary one, silently.
  constexpr std::uint64_t kMaxSeconds = (UINT64_MAX - 999999U) / 1000000U;
  std::uint64_t seconds = 0;
  for (std::size_t k = 1; k < dot; ++k) {
    if (std::isdigit(static_cast<unsigned char>(line[k])) == 0) return failure("timestamp not numeric");
    seconds = seconds * 10U + static_cast<std::uint64_t>(line[k] - '0');
    if (seconds > kMaxSeconds) return failure("timestamp beyond 64 bits of microseconds");
  }
  const std::string fraction = line.substr(dot + 1, close - dot - 1);
  if (fraction.size() != 6) return failure("timestamp needs six digits of microseconds");
  std::uint64_t micros = 0;
  for (char c : fraction) {
    if (std::isdigit(static_cast<unsigned char>(c)) == 0) return failure("timestamp not numeric");
    micros = micros * 10U + static_cast<std::uint64_t>(c - '0');
  }
  // interface
  std::size_t pos = close + 1;
  while (pos < line.size() && line[pos] == ' ') ++pos;
  const std::size_t space = line.find(' ', pos);
  if (space == std::string::npos || space == pos) return failure("expected an interface name");
  CandumpLine out;
  out.interface = line.substr(pos, space - pos);
  pos = space + 1;
  // ID#DATA
  const std::size_t hash = line.find('#', pos);
  if (hash == std::string::npos) return failure("expected ID#DATA");
  const std::string id = line.substr(pos, hash - pos);
  if (id.size() != 3) return failure("expected a 3-digit standard identifier (extended frames are not vservo's)");
  unsigned value = 0;
  for (char c : id) {
    const int d = hex_digit(c);
    if (d < 0) return failure("identifier not hexadecimal");
    value = value * 16U + static_cast<unsigned>(d);
  }
  if (value > protocol::kMaxStandardId) return failure("identifier beyond 11 bits");
  std::string data = line.substr(hash + 1);
  while (!data.empty() && (data.back() == '\r' || data.back() == ' ')) data.pop_back();
  if (!data.empty() && (data[0] == '#' || data[0] == 'R' || data[0] == 'r')) {
    return failure("CAN FD and remote frames are not vservo's");
  }
  if (data.size() % 2 != 0 || data.size() > 16) return failure("data must be 0 to 8 bytes in hex");
  out.frame.frame.id = static_cast<std::uint16_t>(value);
  out.frame.frame.length = static_cast<std::uint8_t>(data.size() / 2);
  for (std::size_t k = 0; k < data.size(); k += 2) {
    const int hi = hex_digit(data[k]);
    const int lo = hex_digit(data[k + 1]);
    if (hi < 0 || lo < 0) return failure("data not hexadecimal");
    out.frame.frame.data[k / 2] = static_cast<std::uint8_t>(hi * 16 + lo);
  }
  out.frame.timestamp_us = seconds * 1000000U + micros;
  out.ok = true;
  return out;
}

namespace {

// A candump line of a classic frame is under 60 characters (an interface name has at most 15):
// anything much longer is not a capture, and reading it whole would take unbounded memory.
constexpr std::size_t kMaxLineLength = 256;

// Reads one line of at most kMaxLineLength characters; false at the end of the input or on a line
// longer than that (`too_long` set).
bool read_bounded_line(std::istream& in, std::string& line, bool& too_long) {
  line.clear();
  too_long = false;
  for (int c = in.get(); c != std::char_traits<char>::eof(); c = in.get()) {
    if (c == '\n') return true;
    if (line.size() == kMaxLineLength) {
      too_long = true;
      return false;
    }
    line += static_cast<char>(c);
  }
  return !line.empty();
}

}  // namespace

CandumpLog read_candump_log(const std::string& path) {
  CandumpLog log;
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(path, error);
  if (error || !std::filesystem::exists(status)) {
    log.error = "cannot open '" + path + "': no such file";
    return log;
  }
  // A directory opens as a stream that reads nothing; a device or a FIFO may never end.
  if (!std::filesystem::is_regular_file(status)) {
    log.error = "'" + path + "' is not a regular file";
    return log;
  }
  std::ifstream in(path);
  if (!in) {
    log.error = "cannot open '" + path + "'";
    return log;
  }
  std::string line;
  bool too_long = false;
  int number = 0;
  while (read_bounded_line(in, line, too_long)) {
    ++number;
    if (line.empty() || line[0] == '#') continue;
    const CandumpLine parsed = parse_candump_line(line);
    if (!parsed.ok) {
      log.error_line = number;
      log.error = path + ":" + std::to_string(number) + ": " + parsed.error;
      log.frames.clear();
      return log;
    }
    log.frames.push_back(parsed.frame);
  }
  if (too_long) {
    log.error_line = number + 1;
    log.error = path + ":" + std::to_string(number + 1) + ": a line longer than " + std::to_string(kMaxLineLength) +
                " characters: not a candump log";
    log.frames.clear();
  } else if (in.bad()) {
    log.error = path + ": read error after line " + std::to_string(number);
    log.frames.clear();
  }
  return log;
}

CandumpWriter::~CandumpWriter() { close(); }

bool CandumpWriter::open(const std::string& path, const std::string& interface) {
  close();
  // The FILE* is owned by this writer alone (no copies) and closed in close(); no gsl::owner here.
  file_ = std::fopen(path.c_str(), "w");  // NOLINT(cppcoreguidelines-owning-memory)
  interface_ = interface;
  return file_ != nullptr;
}

bool CandumpWriter::write(const ReceivedFrame& frame) {
  if (file_ == nullptr) return false;
  const std::string line = format_candump_line(frame, interface_);
  return std::fprintf(file_, "%s\n", line.c_str()) >= 0;
}

bool CandumpWriter::close() {
  if (file_ == nullptr) return true;
  const bool flushed = std::fclose(file_) == 0;  // NOLINT(cppcoreguidelines-owning-memory): see open()
  file_ = nullptr;
  return flushed;
}

}  // namespace vservo::hal
