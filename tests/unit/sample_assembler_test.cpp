// The receiver delivers a sample only when all its frames arrived consistently, and counts every
// rejection by kind: bad CRC, wrong length, repeated and jumping counters, partial and inconsistent
// multi-frame samples.
#include <catch2/catch.hpp>

#include "vservo/protocol/message_catalogue.hpp"
#include "vservo/protocol/message_frames.hpp"
#include "vservo/protocol/sample_assembler.hpp"

using namespace vservo::protocol;

namespace {

const MessageSpec& pose_message() { return message(kObjectPose); }

EncodedSample pose_sample(std::uint8_t counter, double tx = 0.1) {
  SignalValues<double> v{};
  v[kPoseTx] = tx;
  v[kPoseTz] = 0.5;
  v[kPoseInlierRatio] = 0.9;
  const EncodedSample s = encode_sample(pose_message(), v, counter);
  REQUIRE(s.status == FrameStatus::ok);
  return s;
}

struct Receiver {
  SampleAssembler<double> rx{pose_message(), 2};
  ReceiveCounters counters;
  int completed = 0;

  void feed(const CanFrame& frame) {
    if (rx.accept(frame, counters) == SampleEvent::complete) ++completed;
  }
  void feed(const EncodedSample& s) {
    for (int f = 0; f < s.frame_count; ++f) feed(s.frames[static_cast<std::size_t>(f)]);
  }
};

}  // namespace

TEST_CASE("assembler_completes_only_after_the_last_frame_in_any_order") {
  Receiver r;
  const EncodedSample s = pose_sample(3);
  REQUIRE(r.rx.accept(s.frames[2], r.counters) == SampleEvent::pending);
  REQUIRE(r.rx.accept(s.frames[0], r.counters) == SampleEvent::pending);
  REQUIRE(r.rx.accept(s.frames[3], r.counters) == SampleEvent::pending);
  REQUIRE(r.rx.accept(s.frames[1], r.counters) == SampleEvent::complete);
  CHECK(r.rx.values()[kPoseTx] == Approx(0.1).margin(1e-6));
  CHECK(r.counters.samples_ok == 1);
  CHECK(r.counters.frames_ok == 4);
}

TEST_CASE("assembler_rejects_a_repeated_sample") {
  Receiver r;
  r.feed(pose_sample(5));
  r.feed(pose_sample(5));
  CHECK(r.completed == 1);
  CHECK(r.counters.counter_repeats == 1);
}

TEST_CASE("assembler_accepts_small_counter_steps_and_rejects_jumps") {
  Receiver r;
  r.feed(pose_sample(0));
  r.feed(pose_sample(2));  // one sample lost: tolerated (max delta 2), counted
  CHECK(r.completed == 2);
  CHECK(r.counters.samples_lost == 1);
  r.feed(pose_sample(7));  // jump of 5: rejected
  CHECK(r.completed == 2);
  CHECK(r.counters.counter_jumps == 1);
  r.feed(pose_sample(8));  // re-synchronised on 7
  CHECK(r.completed == 3);
}

TEST_CASE("assembler_drops_a_partial_sample_when_the_next_one_starts") {
  Receiver r;
  const EncodedSample first = pose_sample(1, 0.3);
  r.feed(first.frames[0]);
  r.feed(first.frames[1]);
  r.feed(pose_sample(2, 0.2));
  CHECK(r.completed == 1);
  CHECK(r.counters.partial_samples == 1);
  CHECK(r.rx.values()[kPoseTx] == Approx(0.2).margin(1e-6));  // never a mix of the two samples
}

TEST_CASE("assembler_rejects_a_sample_with_a_frame_twice") {
  Receiver r;
  const EncodedSample s = pose_sample(4);
  r.feed(s.frames[0]);
  r.feed(s.frames[0]);
  r.feed(s.frames[1]);
  r.feed(s.frames[2]);
  r.feed(s.frames[3]);
  CHECK(r.completed == 0);
  CHECK(r.counters.partial_samples == 1);
  r.feed(pose_sample(5));
  CHECK(r.completed == 1);
  CHECK(r.counters.partial_samples == 1);  // the discarded sample is counted once
}

TEST_CASE("assembler_counts_bad_crc_and_wrong_length_and_the_sample_never_completes") {
  Receiver r;
  EncodedSample s = pose_sample(6);
  s.frames[1].data[4] = static_cast<std::uint8_t>(s.frames[1].data[4] ^ 1U);
  r.feed(s);
  CHECK(r.counters.crc_errors == 1);
  CHECK(r.completed == 0);
  EncodedSample t = pose_sample(7);
  t.frames[2].length = 5;
  r.feed(t);
  CHECK(r.counters.wrong_length == 1);
  CHECK(r.completed == 0);
  r.feed(pose_sample(8));
  CHECK(r.completed == 1);
  CHECK(r.counters.partial_samples == 2);
}

TEST_CASE("assembler_reset_forgets_the_counter_reference") {
  Receiver r;
  r.feed(pose_sample(9));
  r.rx.reset();
  r.feed(pose_sample(9));  // would be a repeat without the reset
  CHECK(r.completed == 2);
  CHECK(r.counters.counter_repeats == 0);
}

TEST_CASE("single_frame_messages_use_the_same_counter_checks") {
  const MessageSpec& m = message(kControllerCommand);
  SampleAssembler<double> rx(m, 1);
  ReceiveCounters counters;
  SignalValues<double> v{};
  v[kCommandCode] = static_cast<double>(CommandCode::enable);
  CanFrame frame;
  REQUIRE(encode_frame(m, 0, v, 0, frame) == FrameStatus::ok);
  CHECK(rx.accept(frame, counters) == SampleEvent::complete);
  CHECK(rx.accept(frame, counters) == SampleEvent::rejected);  // a replayed command is refused
  CHECK(counters.counter_repeats == 1);
  REQUIRE(encode_frame(m, 0, v, 1, frame) == FrameStatus::ok);
  CHECK(rx.accept(frame, counters) == SampleEvent::complete);
}
