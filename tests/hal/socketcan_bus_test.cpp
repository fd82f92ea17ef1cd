// SocketCAN backend on a real kernel CAN interface. Needs a vcan interface (VSERVO_TEST_CAN, default
// vcan0): where the kernel has none — this project's development and CI machines — every case
// reports "SKIPPED: no CAN interface", which CTest counts as skipped, not passed. The HIL harness
// (tests/hil) provides vcan0 inside a VM.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <string>
#include <thread>

#include "vservo/hal/posix_clock.hpp"
#include "vservo/hal/socketcan_bus.hpp"

using namespace vservo::hal;

namespace {

std::string test_interface() {
  const char* name = std::getenv("VSERVO_TEST_CAN");
  return name != nullptr ? name : "vcan0";
}

bool skip_without_can() {
  if (socketcan_available(test_interface())) return false;
  WARN("SKIPPED: no CAN interface " << test_interface());
  return true;
}

bool receive_within(SocketCanBus& bus, ReceivedFrame& out, int milliseconds) {
  for (int k = 0; k < milliseconds; ++k) {
    if (bus.receive(out)) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return false;
}

}  // namespace

TEST_CASE("socketcan_open_reports_a_missing_interface") {
  SocketCanBus bus;
  CHECK_FALSE(bus.open("vservo-none0"));
  CHECK_FALSE(bus.error().empty());
  CHECK_FALSE(bus.open(""));
  CHECK_FALSE(bus.open(std::string(40, 'x')));
}

TEST_CASE("socketcan_frames_reach_another_socket_with_a_timestamp") {
  if (skip_without_can()) return;
  SocketCanBus a, b;
  REQUIRE(a.open(test_interface()));
  REQUIRE(b.open(test_interface()));
  PosixClock clock;
  CanFrame f;
  f.id = 0x123;
  f.length = 3;
  f.data = {1, 2, 3, 0, 0, 0, 0, 0};
  const std::uint64_t before = clock.now_us();
  REQUIRE(a.send(f) == SendStatus::ok);
  ReceivedFrame r;
  REQUIRE(receive_within(b, r, 1000));
  const std::uint64_t after = clock.now_us();
  CHECK(r.frame == f);
  // On the controller's clock (CLOCK_MONOTONIC, the HAL's contract), not SO_TIMESTAMP's realtime:
  // between the send and the receive, within the 1 µs the conversion rounds to and the
  // microseconds the two clock reads of the conversion are apart.
  CHECK(r.timestamp_us + 50 >= before);
  CHECK(r.timestamp_us <= after + 50);
  ReceivedFrame none;
  CHECK_FALSE(a.receive(none));  // own frames are not echoed unless asked for
}

TEST_CASE("socketcan_kernel_filters_select_identifiers") {
  if (skip_without_can()) return;
  SocketCanBus a, b;
  REQUIRE(a.open(test_interface()));
  REQUIRE(b.open(test_interface()));
  const CanFilter filters[] = {{0x100, 0x7F0}};
  REQUIRE(b.set_filters(filters, 1));
  CanFrame f;
  f.length = 1;
  f.id = 0x210;
  REQUIRE(a.send(f) == SendStatus::ok);
  f.id = 0x105;
  REQUIRE(a.send(f) == SendStatus::ok);
  ReceivedFrame r;
  REQUIRE(receive_within(b, r, 1000));
  CHECK(r.frame.id == 0x105);
}

TEST_CASE("socketcan_fd_sockets_still_exchange_classic_frames") {
  if (skip_without_can()) return;
  SocketCanBus a, b;
  SocketCanOptions fd;
  fd.fd_frames = true;
  REQUIRE(a.open(test_interface()));
  if (!b.open(test_interface(), fd)) {
    WARN("SKIPPED: " << b.error());
    return;
  }
  CanFrame f;
  f.id = 0x321;
  f.length = 8;
  REQUIRE(a.send(f) == SendStatus::ok);
  ReceivedFrame r;
  REQUIRE(receive_within(b, r, 1000));
  CHECK(r.frame == f);
}

#include <linux/can.h>
#include <linux/can/error.h>

TEST_CASE("socketcan_fd_sending_needs_fd_frames") {
  SocketCanBus bus;
  SocketCanOptions options;
  options.send_fd = true;
  CHECK_FALSE(bus.open("vcan0", options));
  CHECK(bus.error().find("fd_frames") != std::string::npos);
}

TEST_CASE("socketcan_fd_frames_sent_with_bit_rate_switch_arrive_intact") {
  if (skip_without_can()) return;
  SocketCanOptions fd;
  fd.fd_frames = true;
  fd.send_fd = true;
  SocketCanBus a, b;
  if (!a.open(test_interface(), fd)) {
    WARN("SKIPPED: " << a.error());
    return;
  }
  SocketCanOptions receive_fd;
  receive_fd.fd_frames = true;
  REQUIRE(b.open(test_interface(), receive_fd));
  CanFrame f;
  f.id = 0x1A5;
  f.length = 8;
  f.data = {8, 7, 6, 5, 4, 3, 2, 1};
  REQUIRE(a.send(f) == SendStatus::ok);
  ReceivedFrame r;
  REQUIRE(receive_within(b, r, 1000));
  CHECK(r.frame == f);
}

TEST_CASE("error_frames_move_the_bus_state_through_iso_11898_fault_confinement") {
  std::uint8_t data[8] = {};
  CHECK(bus_state_after_error_frame(BusState::error_active, CAN_ERR_FLAG | CAN_ERR_BUSOFF, data) == BusState::bus_off);
  CHECK(bus_state_after_error_frame(BusState::bus_off, CAN_ERR_FLAG | CAN_ERR_RESTARTED, data) ==
        BusState::error_active);
  data[1] = CAN_ERR_CRTL_RX_PASSIVE;
  CHECK(bus_state_after_error_frame(BusState::error_active, CAN_ERR_FLAG | CAN_ERR_CRTL, data) ==
        BusState::error_passive);
  data[1] = CAN_ERR_CRTL_TX_PASSIVE;
  CHECK(bus_state_after_error_frame(BusState::error_active, CAN_ERR_FLAG | CAN_ERR_CRTL, data) ==
        BusState::error_passive);
  data[1] = CAN_ERR_CRTL_ACTIVE;
  CHECK(bus_state_after_error_frame(BusState::error_passive, CAN_ERR_FLAG | CAN_ERR_CRTL, data) ==
        BusState::error_active);
  data[1] = CAN_ERR_CRTL_RX_WARNING;  // a warning changes nothing
  CHECK(bus_state_after_error_frame(BusState::error_active, CAN_ERR_FLAG | CAN_ERR_CRTL, data) ==
        BusState::error_active);
  CHECK(bus_state_after_error_frame(BusState::error_passive, CAN_ERR_FLAG | CAN_ERR_TX_TIMEOUT, data) ==
        BusState::error_passive);
}
