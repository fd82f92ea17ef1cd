// CRC-8 SAE J1850 against its published check value, and the E2E frame CRC against single-bit
// corruption of any protected bit (a CRC of degree 8 with a primitive-times-(x+1) polynomial
// detects every single-bit error).
#include <catch2/catch.hpp>

#include <cstring>

#include "vservo/protocol/crc8.hpp"
#include "vservo/protocol/e2e_protection.hpp"

using namespace vservo::protocol;

TEST_CASE("crc8_matches_the_sae_j1850_check_value") {
  const char* text = "123456789";
  // Check value of CRC-8/SAE-J1850 (the CRC catalogue's "check").
  REQUIRE(crc8(reinterpret_cast<const std::uint8_t*>(text), std::strlen(text)) == 0x4B);
  // The AUTOSAR CRC library's table of examples for CRC8 (SAE J1850).
  const std::uint8_t zeros[4] = {0x00, 0x00, 0x00, 0x00};
  const std::uint8_t f2[3] = {0xF2, 0x01, 0x83};
  const std::uint8_t ff[4] = {0xFF, 0xFF, 0xFF, 0xFF};
  const std::uint8_t oa[4] = {0x0F, 0xAA, 0x00, 0x55};
  const std::uint8_t n2[3] = {0x92, 0x6B, 0x55};
  CHECK(crc8(zeros, 4) == 0x59);
  CHECK(crc8(f2, 3) == 0x37);
  CHECK(crc8(ff, 4) == 0x74);
  CHECK(crc8(oa, 4) == 0x79);
  CHECK(crc8(n2, 3) == 0x8C);
}

TEST_CASE("frame_crc_detects_every_single_bit_error") {
  CanFrame frame;
  frame.id = 0x123;
  frame.length = 8;
  for (std::uint8_t k = 1; k < 8; ++k) frame.data[k] = static_cast<std::uint8_t>(17 * k + 3);
  protect_frame(frame);
  REQUIRE(frame_crc_ok(frame));
  for (unsigned bit = 0; bit < 64; ++bit) {
    CanFrame corrupted = frame;
    corrupted.data[bit / 8] = static_cast<std::uint8_t>(corrupted.data[bit / 8] ^ (1U << (bit % 8)));
    CHECK_FALSE(frame_crc_ok(corrupted));
  }
  for (unsigned bit = 0; bit < 11; ++bit) {  // the identifier is protected too
    CanFrame wrong_id = frame;
    wrong_id.id = static_cast<std::uint16_t>(wrong_id.id ^ (1U << bit));
    CHECK_FALSE(frame_crc_ok(wrong_id));
  }
}

TEST_CASE("alive_counter_monitor_classifies_every_delta") {
  AliveCounterMonitor monitor(3);
  REQUIRE(monitor.check(14) == CounterCheck::initial);
  REQUIRE(monitor.check(15) == CounterCheck::ok);
  REQUIRE(monitor.check(0) == CounterCheck::ok);  // wraps modulo 16
  REQUIRE(monitor.check(0) == CounterCheck::repeated);
  REQUIRE(monitor.check(2) == CounterCheck::ok_some_lost);
  REQUIRE(monitor.check(5) == CounterCheck::ok_some_lost);  // delta 3 = max_delta
  REQUIRE(monitor.check(9) == CounterCheck::wrong_sequence);
  REQUIRE(monitor.check(10) == CounterCheck::ok);  // re-synchronised on 9
  monitor.reset();
  REQUIRE(monitor.check(3) == CounterCheck::initial);
  // Every delta from 0 to 15 once.
  for (int delta = 0; delta < 16; ++delta) {
    AliveCounterMonitor m(3);
    m.check(7);
    const CounterCheck expected = delta == 0   ? CounterCheck::repeated
                                  : delta == 1 ? CounterCheck::ok
                                  : delta <= 3 ? CounterCheck::ok_some_lost
                                               : CounterCheck::wrong_sequence;
    CHECK(m.check(static_cast<std::uint8_t>((7 + delta) % 16)) == expected);
  }
}
