// The candump log format (can-utils `candump -l`, read by canplayer, cantools and SavvyCAN):
//
//   (1436509052.249713) vcan0 044#2A366C2BBA
//
// seconds.microseconds, interface, identifier in hex (3 digits for standard frames), '#', data in
// hex. Writing records what a node sent and received; reading gives the frames back with their
// timestamps, or the number of the first line that is not a classic standard frame.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "vservo/hal/can_bus.hpp"

namespace vservo::hal {

std::string format_candump_line(const ReceivedFrame& frame, const std::string& interface);

struct CandumpLine {
  bool ok = false;
  ReceivedFrame frame;
  std::string interface;
  std::string error;  // why the line is not a frame
};
CandumpLine parse_candump_line(const std::string& line);

struct CandumpLog {
  std::vector<ReceivedFrame> frames;
  int error_line = 0;  // 1-based line of the first error, 0 if none or if the file could not be read
  std::string error;   // empty when the whole file was read
  bool ok() const { return error.empty(); }
};
// A regular file only (a directory or a device is refused), lines of at most 256 characters.
CandumpLog read_candump_log(const std::string& path);

class CandumpWriter {
 public:
  CandumpWriter() = default;
  ~CandumpWriter();
  CandumpWriter(const CandumpWriter&) = delete;
  CandumpWriter& operator=(const CandumpWriter&) = delete;

  bool open(const std::string& path, const std::string& interface);
  // False if the writer is not open or the line could not be written.
  bool write(const ReceivedFrame& frame);
  // False if buffered lines could not be flushed (the log is then incomplete).
  bool close();
  bool is_open() const { return file_ != nullptr; }

 private:
  std::FILE* file_ = nullptr;
  std::string interface_;
};

}  // namespace vservo::hal
