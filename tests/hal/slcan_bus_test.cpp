// SlcanBus, the device end of an SLCAN line, against a scripted serial port: it answers the
// adapter commands as slcand expects (CR, BEL, version, flags), delivers `t` frames only while the
// channel is open and through its filters, sends frames as `t` lines, refuses what the protocol
// cannot carry and counts it.
#include <catch2/catch.hpp>

#include <string>

#include "scripted_serial_port.hpp"
#include "vservo/hal/simulated_clock.hpp"
#include "vservo/hal/slcan_bus.hpp"

using namespace vservo::hal;
using vservo::test::ScriptedPort;

namespace {
struct Rig {
  SimulatedClock clock{5000};
  ScriptedPort port;
  SlcanBus bus{port, clock};
};

CanFrame frame(std::uint16_t id, std::uint8_t length) {
  CanFrame f;
  f.id = id;
  f.length = length;
  for (std::uint8_t k = 0; k < length; ++k) f.data[k] = static_cast<std::uint8_t>(0x10 + k);
  return f;
}
}  // namespace

TEST_CASE("slcan_bus_answers_adapter_commands_like_slcand_expects") {
  Rig rig;
  ReceivedFrame r;
  rig.port.type("C\rS6\rV\rF\rO\r");  // slcand's start-up sequence, then version and flags
  CHECK_FALSE(rig.bus.receive(r));
  // C while closed is refused; S6 accepted; V, F replied; O opens.
  CHECK(rig.port.take() == std::string("\a") + "\r" + SlcanBus::kVersionReply + SlcanBus::kStatusReply + "\r");
  CHECK(rig.bus.is_open());
  CHECK(rig.bus.bitrate_code() == 6);
  rig.port.type("S4\rO\rC\rS4\r");  // S and O refused while open; C closes; then S4 accepted
  CHECK_FALSE(rig.bus.receive(r));
  CHECK(rig.port.take() == "\a\a\r\r");
  CHECK_FALSE(rig.bus.is_open());
  CHECK(rig.bus.bitrate_code() == 4);
  CHECK(rig.bus.slcan_counters().refused_lines == 3);
}

TEST_CASE("slcan_bus_delivers_frames_only_while_open_with_timestamps") {
  Rig rig;
  ReceivedFrame r;
  rig.port.type("t1232AABB\r");
  CHECK_FALSE(rig.bus.receive(r));  // closed: refused
  CHECK(rig.port.take() == "\a");
  rig.port.type("O\rt1232AABB\rt4560\r");
  rig.clock.advance(250);
  REQUIRE(rig.bus.receive(r));
  CHECK(r.frame.id == 0x123);
  CHECK(r.frame.length == 2);
  CHECK(r.frame.data[1] == 0xBB);
  CHECK(r.timestamp_us == 5250);
  REQUIRE(rig.bus.receive(r));
  CHECK(r.frame.id == 0x456);
  CHECK(r.frame.length == 0);
  CHECK_FALSE(rig.bus.receive(r));
  CHECK(rig.port.take() == "\rz\rz\r");
  CHECK(rig.bus.counters().received == 2);
}

TEST_CASE("slcan_bus_sends_frames_as_t_lines_only_while_open") {
  Rig rig;
  CHECK(rig.bus.send(frame(0x321, 3)) == SendStatus::io_error);
  CHECK(rig.port.take().empty());
  ReceivedFrame r;
  rig.port.type("O\r");
  CHECK_FALSE(rig.bus.receive(r));
  rig.port.take();
  CHECK(rig.bus.send(frame(0x321, 3)) == SendStatus::ok);
  CHECK(rig.port.take() == "t3213101112\r");
  CHECK(rig.bus.send(frame(0x800, 1)) == SendStatus::invalid_frame);  // CanBus checks before the backend
  rig.port.fail_writes = true;
  CHECK(rig.bus.send(frame(0x1, 0)) == SendStatus::io_error);
  CHECK(rig.bus.counters().sent == 1);
  CHECK(rig.bus.counters().send_failures == 3);
}

TEST_CASE("slcan_bus_filters_and_refuses_what_the_protocol_cannot_carry") {
  Rig rig;
  const CanFilter only_0x100[] = {{0x100, 0x7FF}};
  REQUIRE(rig.bus.set_filters(only_0x100, 1));
  ReceivedFrame r;
  rig.port.type("O\rt2001AA\rT000001001AA\rr1000\rgarbage\rt1001AA\r");
  REQUIRE(rig.bus.receive(r));
  CHECK(r.frame.id == 0x100);
  CHECK_FALSE(rig.bus.receive(r));
  // O ok; 0x200 acknowledged but filtered; T, r refused and counted dropped; garbage refused.
  CHECK(rig.port.take() == "\rz\r\a\a\az\r");
  CHECK(rig.bus.slcan_counters().filtered == 1);
  CHECK(rig.bus.counters().dropped == 2);
  CHECK(rig.bus.slcan_counters().refused_lines == 3);
}
