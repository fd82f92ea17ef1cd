// The in-memory bus behaves like a shared CAN wire: every other node receives each frame once, in
// send order, timestamped; filters select; full queues drop and count; bus-off refuses to send;
// an injector can drop or corrupt frames.
#include <catch2/catch.hpp>

#include "vservo/hal/loopback_bus.hpp"
#include "vservo/hal/simulated_clock.hpp"

using namespace vservo::hal;

namespace {
CanFrame frame(std::uint16_t id, std::uint8_t first_byte = 0) {
  CanFrame f;
  f.id = id;
  f.length = 2;
  f.data[0] = first_byte;
  return f;
}
}  // namespace

TEST_CASE("loopback_delivers_to_every_other_node_in_order_with_timestamps") {
  SimulatedClock clock(1000);
  LoopbackBus bus(clock);
  LoopbackNode a(bus), b(bus), c(bus);
  REQUIRE(a.send(frame(0x100, 1)) == SendStatus::ok);
  clock.advance(50);
  REQUIRE(a.send(frame(0x101, 2)) == SendStatus::ok);
  ReceivedFrame r;
  for (LoopbackNode* node : {&b, &c}) {
    REQUIRE(node->receive(r));
    CHECK(r.frame.id == 0x100);
    CHECK(r.timestamp_us == 1000);
    REQUIRE(node->receive(r));
    CHECK(r.frame.id == 0x101);
    CHECK(r.timestamp_us == 1050);
    CHECK_FALSE(node->receive(r));
  }
  CHECK_FALSE(a.receive(r));  // no echo to the sender
  CHECK(a.counters().sent == 2);
  CHECK(b.counters().received == 2);
}

TEST_CASE("loopback_filters_select_identifiers") {
  SimulatedClock clock;
  LoopbackBus bus(clock);
  LoopbackNode a(bus), b(bus);
  const CanFilter filters[] = {{0x100, 0x7F0}};  // 0x100 … 0x10F
  REQUIRE(b.set_filters(filters, 1));
  a.send(frame(0x105));
  a.send(frame(0x110));
  ReceivedFrame r;
  REQUIRE(b.receive(r));
  CHECK(r.frame.id == 0x105);
  CHECK_FALSE(b.receive(r));
  REQUIRE(b.set_filters(nullptr, 0));  // no filter: everything
  a.send(frame(0x110));
  CHECK(b.receive(r));
  CanFilter too_many[kMaxCanFilters + 1]{};
  CHECK_FALSE(b.set_filters(too_many, kMaxCanFilters + 1));
}

TEST_CASE("loopback_full_queue_drops_and_counts") {
  SimulatedClock clock;
  LoopbackBus bus(clock);
  LoopbackNode a(bus), b(bus);
  for (std::size_t k = 0; k < LoopbackNode::kQueueDepth + 5; ++k) a.send(frame(0x200));
  CHECK(b.pending() == LoopbackNode::kQueueDepth);
  CHECK(b.counters().dropped == 5);
}

TEST_CASE("can_bus_refuses_invalid_frames_and_sending_when_bus_off") {
  SimulatedClock clock;
  LoopbackBus bus(clock);
  LoopbackNode a(bus), b(bus);
  CHECK(a.send(frame(0x800)) == SendStatus::invalid_frame);
  CanFrame long_frame = frame(0x100);
  long_frame.length = 9;
  CHECK(a.send(long_frame) == SendStatus::invalid_frame);
  a.set_state(BusState::bus_off);
  CHECK(a.send(frame(0x100)) == SendStatus::bus_off);
  CHECK(a.counters().send_failures == 3);
  CHECK(b.pending() == 0);
}

TEST_CASE("loopback_injector_drops_or_corrupts_frame_n") {
  struct DropSecondCorruptThird : FrameInjector {
    int seen = 0;
    bool on_frame(CanFrame& f) override {
      ++seen;
      if (seen == 2) return false;
      if (seen == 3) f.data[0] = 0xEE;
      return true;
    }
  } injector;
  SimulatedClock clock;
  LoopbackBus bus(clock);
  bus.set_injector(&injector);
  LoopbackNode a(bus), b(bus);
  for (std::uint8_t k = 1; k <= 3; ++k) a.send(frame(0x100, k));
  ReceivedFrame r;
  REQUIRE(b.receive(r));
  CHECK(r.frame.data[0] == 1);
  REQUIRE(b.receive(r));
  CHECK(r.frame.data[0] == 0xEE);
  CHECK_FALSE(b.receive(r));
  CHECK(bus.frames_on_wire() == 2);
}

TEST_CASE("loopback_bus_has_a_fixed_number_of_nodes") {
  SimulatedClock clock;
  LoopbackBus bus(clock);
  LoopbackNode n0(bus), n1(bus), n2(bus), n3(bus), n4(bus), n5(bus), n6(bus), n7(bus);
  LoopbackNode extra(bus);
  CHECK(n7.attached());
  CHECK_FALSE(extra.attached());
  CHECK(extra.send(frame(0x100)) == SendStatus::io_error);
}
