// ControllerLink's TrackingStatus: the operator information it carries (image count, processing
// time) never makes the status itself fail to go out — on a stalled machine or in a long run the
// lockstep controller would otherwise wait for a trigger that never comes (seen in the VM: a
// 655.36 ms measurement). The count wraps with its 16-bit field, the time saturates at its maximum.
#include <catch2/catch.hpp>

#include "controller_session.hpp"

#include "vservo/hal/loopback_bus.hpp"
#include "vservo/hal/simulated_clock.hpp"
#include "vservo/host/controller_link.hpp"
#include "vservo/protocol/message_catalogue.hpp"
#include "vservo/protocol/sample_assembler.hpp"

using namespace vservo;

namespace {

struct Received {
  double images = -1.0;
  double time_ms = -1.0;
  double state = -1.0;
};

Received send_and_decode(int images, double time_ms) {
  hal::SimulatedClock clock(0);
  hal::LoopbackBus bus(clock);
  hal::LoopbackNode host(bus);
  hal::LoopbackNode controller(bus);
  ControllerLink link(host, test::kTestKey);
  test::ControllerSession session;
  session.open(link, controller);
  REQUIRE(link.tracking(protocol::TrackingState::tracking, images, time_ms).ok());
  protocol::SampleAssembler<double> rx(protocol::message(protocol::kTrackingStatus), 1, &session.channel());
  protocol::ReceiveCounters counters;
  hal::ReceivedFrame f;
  REQUIRE(controller.receive(f));
  REQUIRE(rx.accept(f.frame, counters) == protocol::SampleEvent::pending);
  REQUIRE(controller.receive(f));  // the authenticator
  REQUIRE(rx.accept(f.frame, counters) == protocol::SampleEvent::complete);
  return {rx.values()[protocol::kTrackingImages], rx.values()[protocol::kTrackingTime],
          rx.values()[protocol::kTrackingState]};
}

}  // namespace

TEST_CASE("tracking_status_carries_count_and_time_as_given_within_their_fields") {
  const Received r = send_and_decode(12, 3.25);
  CHECK(r.images == 12.0);
  CHECK(r.time_ms == Approx(3.25).margin(0.005));  // the field's resolution is 0.01 ms
  CHECK(r.state == static_cast<double>(protocol::TrackingState::tracking));
}

TEST_CASE("tracking_status_wraps_the_image_count_and_saturates_the_time") {
  const Received r = send_and_decode(70000, 1000.0);
  CHECK(r.images == 70000.0 - 65536.0);
  CHECK(r.time_ms == Approx(655.35).margin(0.005));
  const Received negative = send_and_decode(-5, -1.0);
  CHECK(negative.images == 0.0);
  CHECK(negative.time_ms == 0.0);
}
