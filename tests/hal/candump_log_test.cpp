// candump log lines as can-utils writes them: formatting, parsing back, and the line number of
// the first malformed line.
#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>

#include "vservo/hal/candump_log.hpp"
#include "vservo/hal/replay_bus.hpp"
#include "vservo/hal/simulated_clock.hpp"

using namespace vservo::hal;

TEST_CASE("candump_line_matches_can_utils_format_and_parses_back") {
  ReceivedFrame f;
  f.frame.id = 0x044;
  f.frame.length = 5;
  f.frame.data = {0x2A, 0x36, 0x6C, 0x2B, 0xBA, 0, 0, 0};
  f.timestamp_us = 1436509052249713ULL;
  const std::string line = format_candump_line(f, "vcan0");
  CHECK(line == "(1436509052.249713) vcan0 044#2A366C2BBA");
  const CandumpLine back = parse_candump_line(line);
  REQUIRE(back.ok);
  CHECK(back.interface == "vcan0");
  CHECK(back.frame.frame == f.frame);
  CHECK(back.frame.timestamp_us == f.timestamp_us);
  const CandumpLine empty = parse_candump_line("(0.000001) can0 7FF#");
  REQUIRE(empty.ok);
  CHECK(empty.frame.frame.length == 0);
}

TEST_CASE("candump_parser_rejects_what_is_not_a_classic_standard_frame") {
  for (const char* bad :
       {"", "1.0 can0 123#00", "(1.00001) can0 123#00", "(1.000001) can0", "(1.000001) can0 12345678#00",
        "(1.000001) can0 800#00", "(1.000001) can0 123#0", "(1.000001) can0 123#001122334455667788",
        "(1.000001) can0 123##1122", "(1.000001) can0 123#R", "(1.000001) can0 12G#00", "(1.000001) can0 123#0G"}) {
    INFO(bad);
    const CandumpLine parsed = parse_candump_line(bad);
    CHECK_FALSE(parsed.ok);
    CHECK_FALSE(parsed.error.empty());
  }
}

TEST_CASE("candump_timestamps_beyond_64_bits_of_microseconds_are_refused_not_wrapped") {
  // The largest timestamp that fits reads back exactly; one second more would wrap around to an
  // arbitrary time (1790755978797550978 s read as a time in 1970), and a replay would follow it.
  const CandumpLine last = parse_candump_line("(18446744073708.999999) can0 123#00");
  REQUIRE(last.ok);
  CHECK(last.frame.timestamp_us == 18446744073708999999ULL);
  for (const char* beyond : {"(18446744073709.000000) can0 123#00", "(1790755978797550978.352477) vcan0 200#FD00",
                             "(99999999999999999999999999.000000) can0 123#00"}) {
    INFO(beyond);
    const CandumpLine parsed = parse_candump_line(beyond);
    CHECK_FALSE(parsed.ok);
    CHECK(parsed.error.find("64 bits") != std::string::npos);
  }
}

TEST_CASE("candump_log_reports_the_first_bad_line") {
  const std::string path = "candump_log_test.log";
  {
    std::ofstream out(path);
    out << "(10.000000) vcan0 100#01\n# a comment\n(10.010000) vcan0 101#0203\n(10.020000) vcan0 1#\n";
  }
  const CandumpLog log = read_candump_log(path);
  CHECK(log.error_line == 4);
  CHECK(log.error.find(":4:") != std::string::npos);
  CHECK(log.frames.empty());
  static_cast<void>(std::remove(path.c_str()));
  CHECK(read_candump_log("no/such/file.log").error.find("cannot open") != std::string::npos);
}

TEST_CASE("candump_log_refuses_what_is_not_a_regular_file_and_lines_without_end") {
  // A missing file, a directory (it opens as a stream that reads nothing) and a device (it may
  // never end) are errors, not empty logs; so is a line far longer than any candump line.
  const CandumpLog missing = read_candump_log("no/such/file.log");
  CHECK_FALSE(missing.ok());
  CHECK(missing.error.find("no such file") != std::string::npos);
  CHECK(read_candump_log(".").error.find("not a regular file") != std::string::npos);
  CHECK(read_candump_log("/dev/zero").error.find("not a regular file") != std::string::npos);
  const std::string path = "candump_long_line.log";
  {
    std::ofstream out(path);
    out << "(10.000000) vcan0 100#01\n" << std::string(257, '0') << "\n";
  }
  const CandumpLog log = read_candump_log(path);
  CHECK_FALSE(log.ok());
  CHECK(log.error_line == 2);
  CHECK(log.error.find("longer than 256") != std::string::npos);
  CHECK(log.frames.empty());
  {
    std::ofstream out(path);
    out << "(10.000000) vcan0 100#01\n(10.010000) vcan0 101#02";  // the last line without its newline
  }
  CHECK(read_candump_log(path).frames.size() == 2);
  static_cast<void>(std::remove(path.c_str()));
}

TEST_CASE("candump_writer_and_reader_round_trip_a_recording") {
  const std::string path = "candump_round_trip.log";
  CandumpWriter writer;
  REQUIRE(writer.open(path, "vcan0"));
  for (std::uint8_t k = 0; k < 10; ++k) {
    ReceivedFrame f;
    f.frame.id = static_cast<std::uint16_t>(0x100 + k);
    f.frame.length = k % 9;
    f.frame.data[0] = k;
    f.timestamp_us = 5000000U + 10000U * k;
    writer.write(f);
  }
  writer.close();
  const CandumpLog log = read_candump_log(path);
  REQUIRE(log.error.empty());
  REQUIRE(log.frames.size() == 10);
  CHECK(log.frames[9].frame.id == 0x109);
  CHECK(log.frames[9].timestamp_us == 5090000U);
  static_cast<void>(std::remove(path.c_str()));
}

TEST_CASE("replay_bus_releases_frames_at_their_recorded_intervals") {
  std::vector<ReceivedFrame> frames(3);
  for (std::size_t k = 0; k < 3; ++k) {
    frames[k].frame.id = static_cast<std::uint16_t>(0x100 + k);
    frames[k].frame.length = 1;
    frames[k].timestamp_us = 7000000U + 10000U * k;
  }
  SimulatedClock clock(100);
  ReplayBus bus(frames, clock, 100);
  ReceivedFrame r;
  REQUIRE(bus.receive(r));
  CHECK(r.frame.id == 0x100);
  CHECK(r.timestamp_us == 100);
  CHECK_FALSE(bus.receive(r));  // the next one is due 10 ms later
  CHECK(bus.next_due_us() == 10100);
  clock.set(20100);
  REQUIRE(bus.receive(r));
  CHECK(r.frame.id == 0x101);
  REQUIRE(bus.receive(r));
  CHECK(r.frame.id == 0x102);
  CHECK(bus.finished());
  CanFrame out;
  out.id = 0x180;
  REQUIRE(bus.send(out) == SendStatus::ok);
  CHECK(bus.sent().size() == 1);
}
