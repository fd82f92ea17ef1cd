// The lockstep queue over another bus (hal/lockstep_queue_bus.hpp, the Cortex-M lockstep image's):
// frames move from the underlying bus until a trigger and no further, so the frames behind it wait
// for the next step; the step drains them in order with no real-time stamp; the controller's
// filters reach the underlying bus; a full queue drops and counts its oldest frames and still
// takes the trigger; sends go straight through.
#include <catch2/catch.hpp>

#include "vservo/hal/lockstep_queue_bus.hpp"
#include "vservo/hal/loopback_bus.hpp"
#include "vservo/hal/simulated_clock.hpp"
#include "vservo/protocol/e2e_protection.hpp"
#include "vservo/protocol/message_catalogue.hpp"

using namespace vservo;
using protocol::StepTrigger;

namespace {

// The last frame of a sample of `message` (the one that completes it), tagged in its third byte.
protocol::CanFrame frame_of(protocol::MessageIndex message, std::uint8_t tag = 0) {
  protocol::CanFrame f;
  const protocol::MessageSpec& spec = protocol::message(message);
  f.id = spec.id;
  f.length = spec.length;
  f.data[1] = static_cast<std::uint8_t>((spec.frame_count - 1) << 4);
  f.data[2] = tag;
  protocol::protect_frame(f);
  return f;
}

struct Fixture {
  hal::SimulatedClock clock{5000000};  // a stamp the queue must not pass on
  hal::LoopbackBus wire{clock};
  hal::LoopbackNode tracker{wire};
  hal::LoopbackNode controller_port{wire};
};

}  // namespace

TEST_CASE("lockstep_queue_moves_frames_up_to_the_trigger_and_leaves_the_rest_for_the_next_step") {
  Fixture f;
  hal::LockstepQueueBus<8> bus(f.controller_port);
  f.tracker.send(frame_of(protocol::kMomentSample, 1));
  f.tracker.send(frame_of(protocol::kTrackingStatus, 2));
  f.tracker.send(frame_of(protocol::kMomentSample, 3));
  CHECK(bus.take_until_trigger() == StepTrigger::measurement);
  CHECK(bus.queued() == 2);
  hal::ReceivedFrame r;
  REQUIRE(bus.receive(r));
  CHECK(r.frame.data[2] == 1);
  CHECK(r.timestamp_us == 0);  // simulated time: the step's, not the line's
  REQUIRE(bus.receive(r));
  CHECK(r.frame.data[2] == 2);
  CHECK_FALSE(bus.receive(r));  // the frame behind the trigger is not this step's
  CHECK(bus.take_until_trigger() == StepTrigger::none);
  REQUIRE(bus.receive(r));
  CHECK(r.frame.data[2] == 3);
  f.tracker.send(frame_of(protocol::kControllerCommand));
  CHECK(bus.take_until_trigger() == StepTrigger::command);
}

TEST_CASE("lockstep_queue_gives_the_filters_to_the_underlying_bus_and_sends_through_it") {
  Fixture f;
  hal::LockstepQueueBus<8> bus(f.controller_port);
  const hal::CanFilter only_status{protocol::message(protocol::kTrackingStatus).id, 0x7FF};
  REQUIRE(bus.set_filters(&only_status, 1));
  CHECK_FALSE(f.controller_port.accepts(protocol::message(protocol::kMomentSample).id));
  f.tracker.send(frame_of(protocol::kMomentSample));
  f.tracker.send(frame_of(protocol::kTrackingStatus));
  CHECK(bus.take_until_trigger() == StepTrigger::measurement);
  CHECK(bus.queued() == 1);
  REQUIRE(bus.send(frame_of(protocol::kCameraVelocity)) == hal::SendStatus::ok);
  hal::ReceivedFrame r;
  REQUIRE(f.tracker.receive(r));
  CHECK(r.frame.id == protocol::message(protocol::kCameraVelocity).id);
}

TEST_CASE("lockstep_queue_full_drops_its_oldest_frames_counted_and_still_takes_the_trigger") {
  Fixture f;
  hal::LockstepQueueBus<4> bus(f.controller_port);
  for (std::uint8_t k = 0; k < 6; ++k) f.tracker.send(frame_of(protocol::kMomentSample, k));
  f.tracker.send(frame_of(protocol::kTrackingStatus, 6));
  CHECK(bus.take_until_trigger() == StepTrigger::measurement);
  CHECK(bus.counters().dropped == 3);
  CHECK(bus.queued() == 4);
  hal::ReceivedFrame r;
  for (std::uint8_t k = 3; k <= 6; ++k) {
    REQUIRE(bus.receive(r));
    CHECK(r.frame.data[2] == k);
  }
}

TEST_CASE("lockstep_queue_takes_no_step_on_a_corrupted_trigger") {
  Fixture f;
  hal::LockstepQueueBus<4> bus(f.controller_port);
  protocol::CanFrame corrupted = frame_of(protocol::kTrackingStatus);
  corrupted.data[3] ^= 0x01U;
  f.tracker.send(corrupted);
  CHECK(bus.take_until_trigger() == StepTrigger::none);
  CHECK(bus.queued() == 1);  // queued all the same: the controller counts its CRC error
}
