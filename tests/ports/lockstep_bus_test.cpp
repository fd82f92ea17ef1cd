// The lockstep bus (firmware/ports/linux): which frames end a lockstep period, that frames are
// queued in order until one does, that the controller's acceptance filters apply to pushed frames
// as the kernel applies them to live ones, that a full queue drops and counts its oldest frames
// (a trigger always gets in), and that queued
// frames carry no real-time stamp into simulated time.
#include <catch2/catch.hpp>

#include "vservo/ports/linux/lockstep_bus.hpp"
#include "vservo/ports/linux/recording_bus.hpp"
#include "vservo/protocol/e2e_protection.hpp"
#include "vservo/protocol/message_catalogue.hpp"

using namespace vservo;
using linux_port::LockstepBus;
using linux_port::RecordingBus;
using linux_port::StepTrigger;

namespace {

// The last frame of a sample of `message` (its authenticator, the frame that completes it), or frame
// `index`.
hal::ReceivedFrame frame_of(protocol::MessageIndex message, std::uint8_t tag = 0, int index = -1) {
  hal::ReceivedFrame r;
  const protocol::MessageSpec& spec = protocol::message(message);
  r.frame.id = spec.id;
  r.frame.length = spec.length;
  const int frame = index >= 0 ? index : spec.frame_count - 1;
  r.frame.data[1] = static_cast<std::uint8_t>(frame << 4);
  r.frame.data[2] = tag;
  protocol::protect_frame(r.frame);
  r.timestamp_us = 123456789;
  return r;
}

}  // namespace

TEST_CASE("lockstep_trigger_is_the_tracking_status_or_a_command_with_a_good_crc") {
  CHECK(linux_port::trigger_of(frame_of(protocol::kTrackingStatus).frame) == StepTrigger::measurement);
  CHECK(linux_port::trigger_of(frame_of(protocol::kControllerCommand).frame) == StepTrigger::command);
  CHECK(linux_port::trigger_of(frame_of(protocol::kSessionRequest).frame) == StepTrigger::command);
  CHECK(linux_port::trigger_of(frame_of(protocol::kArmJoinRequest).frame) == StepTrigger::command);
  // A sample's first frame does not complete it, but for a stop, which acts at its first frame.
  CHECK(linux_port::trigger_of(frame_of(protocol::kTrackingStatus, 0, 0).frame) == StepTrigger::none);
  CHECK(linux_port::trigger_of(frame_of(protocol::kControllerCommand, 1, 0).frame) == StepTrigger::none);
  const auto stop = static_cast<std::uint8_t>(protocol::CommandCode::stop);
  CHECK(linux_port::trigger_of(frame_of(protocol::kControllerCommand, stop, 0).frame) == StepTrigger::command);
  CHECK(linux_port::trigger_of(frame_of(protocol::kMomentSample).frame) == StepTrigger::none);
  CHECK(linux_port::trigger_of(frame_of(protocol::kSetGain).frame) == StepTrigger::none);
  hal::ReceivedFrame corrupted = frame_of(protocol::kTrackingStatus);
  corrupted.frame.data[3] ^= 0x01U;  // one bit: the CRC no longer matches
  CHECK(linux_port::trigger_of(corrupted.frame) == StepTrigger::none);
}

TEST_CASE("lockstep_bus_delivers_pushed_frames_in_order_without_their_real_time_stamps") {
  RecordingBus inner;
  LockstepBus bus(inner, -1);
  CHECK(bus.push_frame(frame_of(protocol::kMomentSample, 1)) == StepTrigger::none);
  CHECK(bus.push_frame(frame_of(protocol::kMomentSample, 2)) == StepTrigger::none);
  CHECK(bus.push_frame(frame_of(protocol::kTrackingStatus, 3)) == StepTrigger::measurement);
  for (std::uint8_t tag = 1; tag <= 3; ++tag) {
    hal::ReceivedFrame out;
    REQUIRE(bus.receive(out));
    CHECK(out.frame.data[2] == tag);
    CHECK(out.timestamp_us == 0);  // the controller counts from the drain, in simulated time
  }
  hal::ReceivedFrame none;
  CHECK_FALSE(bus.receive(none));
  CHECK(bus.wait_for_trigger(0) == StepTrigger::none);  // nothing to wait on: returns at once
}

TEST_CASE("lockstep_bus_applies_the_acceptance_filters_to_pushed_frames") {
  RecordingBus inner;
  LockstepBus bus(inner, -1);
  const hal::CanFilter only_commands{protocol::id_of(protocol::kControllerCommand), protocol::kMaxStandardId};
  REQUIRE(bus.set_filters(&only_commands, 1));
  CHECK(bus.push_frame(frame_of(protocol::kTrackingStatus)) == StepTrigger::none);  // filtered: not a trigger
  CHECK(bus.queued() == 0);
  CHECK(bus.push_frame(frame_of(protocol::kControllerCommand)) == StepTrigger::command);
  CHECK(bus.queued() == 1);
}

TEST_CASE("lockstep_bus_full_queue_drops_and_counts_its_oldest_frames") {
  RecordingBus inner;
  LockstepBus bus(inner, -1);
  for (std::size_t k = 0; k < LockstepBus::kCapacity + 5; ++k) {
    bus.push_frame(frame_of(protocol::kMomentSample, static_cast<std::uint8_t>(k % 256)));
  }
  CHECK(bus.queued() == LockstepBus::kCapacity);
  CHECK(bus.counters().dropped == 5);
  hal::ReceivedFrame first;
  REQUIRE(bus.receive(first));
  CHECK(first.frame.data[2] == 5);  // frames 0 … 4 gave way
}

TEST_CASE("lockstep_bus_full_of_other_frames_still_takes_the_trigger_and_drains") {
  // A flood of non-trigger frames fills the queue; the tracker's TrackingStatus must still end the
  // period (a step drains the queue), or nothing would ever drain it again.
  RecordingBus inner;
  LockstepBus bus(inner, -1);
  for (std::size_t k = 0; k < LockstepBus::kCapacity; ++k) {
    CHECK(bus.push_frame(frame_of(protocol::kMomentSample)) == StepTrigger::none);
  }
  CHECK(bus.push_frame(frame_of(protocol::kTrackingStatus, 7)) == StepTrigger::measurement);
  CHECK(bus.queued() == LockstepBus::kCapacity);
  hal::ReceivedFrame f;
  std::size_t drained = 0;
  while (bus.receive(f)) ++drained;
  CHECK(drained == LockstepBus::kCapacity);
  CHECK(f.frame.id == protocol::id_of(protocol::kTrackingStatus));
  CHECK(f.frame.data[2] == 7);
}

TEST_CASE("lockstep_bus_sends_through_to_the_inner_bus") {
  RecordingBus inner;
  LockstepBus bus(inner, -1);
  REQUIRE(bus.send(frame_of(protocol::kCameraVelocity).frame) == hal::SendStatus::ok);
  REQUIRE(inner.sent().size() == 1);
  CHECK(inner.sent()[0].id == protocol::id_of(protocol::kCameraVelocity));
}
