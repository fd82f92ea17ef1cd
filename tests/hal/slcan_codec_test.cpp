// The SLCAN codec (Lawicel ASCII): every standard identifier and every length round-trips through
// encode_slcan_frame/parse_slcan_line; the byte values are exhaustive per position; hex is read in either case;
// every malformed line (bad hex, wrong length digit, missing or extra digits, out-of-range
// identifiers) is `invalid`, and extended/remote frames are recognised as such, not misread.
#include <catch2/catch.hpp>

#include <cstring>
#include <string>

#include "vservo/hal/slcan_codec.hpp"

using namespace vservo::hal;

namespace {
std::string encode(const CanFrame& frame) {
  char out[kSlcanMaxLineLength + 1];
  const std::size_t n = encode_slcan_frame(frame, out);
  return std::string(out, n);
}
SlcanLine parse(const std::string& text) { return parse_slcan_line(text.data(), text.size()); }
}  // namespace

TEST_CASE("slcan_every_identifier_and_length_round_trips") {
  for (std::uint16_t id = 0; id <= vservo::protocol::kMaxStandardId; ++id) {
    for (std::uint8_t length = 0; length <= 8; ++length) {
      CanFrame f;
      f.id = id;
      f.length = length;
      for (std::uint8_t k = 0; k < length; ++k) f.data[k] = static_cast<std::uint8_t>(id * 7 + k * 31);
      const std::string line = encode(f);
      REQUIRE(line.size() == 5u + 2u * length + 1u);  // t, 3 id digits, length digit, data, CR
      REQUIRE(line.back() == '\r');
      const SlcanLine parsed = parse(line.substr(0, line.size() - 1));
      REQUIRE(parsed.kind == SlcanLineKind::data_frame);
      REQUIRE(parsed.frame == f);
    }
  }
}

TEST_CASE("slcan_every_byte_value_round_trips_in_every_position") {
  for (int position = 0; position < 8; ++position) {
    for (int value = 0; value < 256; ++value) {
      CanFrame f;
      f.id = 0x123;
      f.length = 8;
      f.data[static_cast<std::size_t>(position)] = static_cast<std::uint8_t>(value);
      const std::string line = encode(f);
      const SlcanLine parsed = parse(line.substr(0, line.size() - 1));
      REQUIRE(parsed.kind == SlcanLineKind::data_frame);
      REQUIRE(parsed.frame == f);
    }
  }
}

TEST_CASE("slcan_writes_the_lawicel_format_and_reads_either_case") {
  CanFrame f;
  f.id = 0x7AB;
  f.length = 3;
  f.data = {0xDE, 0xAD, 0x0F};
  CHECK(encode(f) == "t7AB3DEAD0F\r");
  const SlcanLine lower = parse("t7ab3dead0f");
  REQUIRE(lower.kind == SlcanLineKind::data_frame);
  CHECK(lower.frame == f);
  CHECK(encode(CanFrame{}) == "t0000\r");
}

TEST_CASE("slcan_commands_parse_with_their_arguments") {
  CHECK(parse("O").kind == SlcanLineKind::open);
  CHECK(parse("C").kind == SlcanLineKind::close);
  CHECK(parse("V").kind == SlcanLineKind::version);
  CHECK(parse("F").kind == SlcanLineKind::status_flags);
  for (char n = '0'; n <= '8'; ++n) {
    const SlcanLine s = parse(std::string("S") + n);
    REQUIRE(s.kind == SlcanLineKind::bitrate);
    CHECK(s.bitrate_code == n - '0');
  }
  for (const char* bad : {"S9", "S", "S10", "Ox", "C1", "V2", "Fz", "X", "z", "", "s6"}) {
    INFO("line '" << bad << "'");
    CHECK(parse(bad).kind == SlcanLineKind::invalid);
  }
}

TEST_CASE("slcan_malformed_frames_are_invalid") {
  for (const char* bad : {
           "t",            // nothing
           "t12",          // short identifier
           "t123",         // no length digit
           "t1239",        // length 9
           "t1232AA",      // one byte short
           "t1232AABBCC",  // one byte extra
           "t1231A",       // half a byte
           "t12G1AA",      // bad hex in the identifier
           "t1231AG",      // bad hex in the data
           "t8001AA",      // identifier beyond 11 bits
           "t123 1AA",     // space
       }) {
    INFO("line '" << bad << "'");
    CHECK(parse(bad).kind == SlcanLineKind::invalid);
  }
}

TEST_CASE("slcan_extended_and_remote_frames_are_recognised_not_misread") {
  CHECK(parse("T1234567F2AABB").kind == SlcanLineKind::extended_frame);
  CHECK(parse("T1FFFFFFF0").kind == SlcanLineKind::extended_frame);
  CHECK(parse("T200000000").kind == SlcanLineKind::invalid);  // beyond 29 bits
  CHECK(parse("T12345672AA").kind == SlcanLineKind::invalid);
  CHECK(parse("r1232").kind == SlcanLineKind::remote_frame);  // a remote frame carries a length, no data
  CHECK(parse("r1232AABB").kind == SlcanLineKind::invalid);
  CHECK(parse("R123456782").kind == SlcanLineKind::remote_frame);
}

TEST_CASE("slcan_line_assembler_splits_on_cr_ignores_lf_and_resynchronises_after_garbage") {
  SlcanLineAssembler assembler;
  int lines = 0;
  SlcanLine last;
  auto feed = [&](const std::string& text) {
    for (char c : text) {
      if (assembler.push(c)) {
        ++lines;
        last = assembler.line();
      }
    }
  };
  feed("O\r\n");
  CHECK(lines == 1);
  CHECK(last.kind == SlcanLineKind::open);
  feed("t1001AA");
  CHECK(lines == 1);  // not complete without CR
  feed("\r");
  REQUIRE(lines == 2);
  CHECK(last.kind == SlcanLineKind::data_frame);
  CHECK(last.frame.data[0] == 0xAA);
  feed(std::string(200, 'x') + "\r");  // longer than any command: one invalid line
  CHECK(lines == 3);
  CHECK(last.kind == SlcanLineKind::invalid);
  feed("t2000\r");  // and the next line parses again
  CHECK(lines == 4);
  CHECK(last.kind == SlcanLineKind::data_frame);
  CHECK(last.frame.id == 0x200);
}
