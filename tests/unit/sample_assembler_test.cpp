// The receiver delivers a sample only when all its frames arrived consistently, and counts every
// rejection by kind: bad CRC, wrong length, repeated and jumping counters, partial and inconsistent
// multi-frame samples, and authentication failures: a forged, replayed or out-of-session sample
// changes nothing.
#include <catch2/catch.hpp>

#include "vservo/protocol/message_catalogue.hpp"
#include "vservo/protocol/message_frames.hpp"
#include "vservo/protocol/sample_assembler.hpp"
#include "vservo/protocol/sample_authentication.hpp"

using namespace vservo::protocol;

namespace {

const MessageSpec& pose_message() { return message(kObjectPose); }

constexpr AesKey kKey = {9, 8, 7, 6, 5, 4, 3, 2, 1, 0, 1, 2, 3, 4, 5, 6};

SecureChannel& channel() {
  static SecureChannel c = [] {
    SecureChannel made(kKey);
    made.set_session(0xC0DE0001U);
    return made;
  }();
  return c;
}

// An authentic pose sample; each call takes the next freshness value unless one is given.
EncodedSample pose_sample(std::uint8_t counter, double tx = 0.1, std::int64_t freshness = -1) {
  static std::uint32_t next_freshness = 0;
  SignalValues<double> v{};
  v[kPoseTx] = tx;
  v[kPoseTz] = 0.5;
  v[kPoseInlierRatio] = 0.9;
  EncodedSample s = encode_sample(pose_message(), v, counter);
  REQUIRE(s.status == FrameStatus::ok);
  const std::uint32_t fv = freshness >= 0 ? static_cast<std::uint32_t>(freshness) : next_freshness++;
  authenticate(pose_message(), s.frames.data(), channel(), fv);
  return s;
}

struct Receiver {
  SampleAssembler<double> rx{pose_message(), 2, &channel()};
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
  REQUIRE(r.rx.accept(s.frames[4], r.counters) == SampleEvent::pending);
  REQUIRE(r.rx.accept(s.frames[0], r.counters) == SampleEvent::pending);
  REQUIRE(r.rx.accept(s.frames[3], r.counters) == SampleEvent::pending);
  REQUIRE(r.rx.accept(s.frames[1], r.counters) == SampleEvent::complete);
  CHECK(r.rx.values()[kPoseTx] == Approx(0.1).margin(1e-6));
  CHECK(r.counters.samples_ok == 1);
  CHECK(r.counters.frames_ok == 5);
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
  r.feed(s.frames[4]);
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

TEST_CASE("command_samples_use_the_same_counter_checks") {
  const MessageSpec& m = message(kControllerCommand);
  SampleAssembler<double> rx(m, 1, &channel());
  ReceiveCounters counters;
  SignalValues<double> v{};
  v[kCommandCode] = static_cast<double>(CommandCode::enable);
  const auto sample = [&](std::uint8_t counter, std::uint32_t freshness) {
    EncodedSample s = encode_sample(m, v, counter);
    authenticate(m, s.frames.data(), channel(), freshness);
    return s;
  };
  const auto feed = [&](const EncodedSample& s) {
    CHECK(rx.accept(s.frames[0], counters) == SampleEvent::pending);
    return rx.accept(s.frames[1], counters);
  };
  CHECK(feed(sample(0, 0)) == SampleEvent::complete);
  CHECK(feed(sample(0, 1)) == SampleEvent::rejected);  // authentic, but the alive counter repeats
  CHECK(counters.counter_repeats == 1);
  CHECK(feed(sample(1, 2)) == SampleEvent::complete);
}

TEST_CASE("a_sample_with_a_forged_mac_is_refused_and_changes_no_counter_state") {
  Receiver r;
  r.feed(pose_sample(1));
  EncodedSample forged = pose_sample(2, 0.4);
  forged.frames[4].data[7] = static_cast<std::uint8_t>(forged.frames[4].data[7] ^ 0x01U);
  protect_frame(forged.frames[4]);  // the CRC recomputed, as an attacker with the DBC would
  r.feed(forged);
  CHECK(r.completed == 1);
  CHECK(r.counters.authentication_failures == 1);
  CHECK(r.counters.crc_errors == 0);
  r.feed(pose_sample(2));  // counter 2 is still the next one: the forgery took nothing
  CHECK(r.completed == 2);
  CHECK(r.counters.counter_jumps == 0);
  CHECK(r.counters.counter_repeats == 0);
}

TEST_CASE("a_changed_value_under_the_original_mac_is_refused") {
  Receiver r;
  EncodedSample s = pose_sample(3, 0.1);
  EncodedSample other = pose_sample(3, 0.7);  // a data frame of another sample, same counter
  s.frames[0] = other.frames[0];
  r.feed(s);
  CHECK(r.completed == 0);
  CHECK(r.counters.authentication_failures == 1);
}

TEST_CASE("a_replayed_authentic_sample_is_refused") {
  Receiver r;
  const EncodedSample first = pose_sample(4);
  r.feed(first);
  r.feed(pose_sample(5));
  EncodedSample replayed = first;  // its freshness was used: checked 65536 higher, its MAC fails
  r.feed(replayed);
  CHECK(r.completed == 2);
  CHECK(r.counters.authentication_failures == 1);
}

TEST_CASE("freshness_rebuilds_the_full_value_across_the_16_bit_wrap") {
  Receiver r;
  r.feed(pose_sample(0, 0.1, 65534));
  r.feed(pose_sample(1, 0.1, 65535));
  r.feed(pose_sample(2, 0.1, 65536));   // low bits 0: the receiver takes it for 65536
  r.feed(pose_sample(3, 0.1, 65536 + 40));  // 39 lost in between: still authentic
  CHECK(r.completed == 4);
  CHECK(r.counters.authentication_failures == 0);
  r.feed(pose_sample(4, 0.1, 100));  // an old value: seen as 131172, its MAC fails
  CHECK(r.completed == 4);
  CHECK(r.counters.authentication_failures == 1);
}

TEST_CASE("a_sample_of_another_session_or_key_is_refused") {
  Receiver r;
  SecureChannel other_session(kKey);
  other_session.set_session(channel().session() + 1);
  SecureChannel other_key(AesKey{1});
  other_key.set_session(channel().session());
  for (const SecureChannel* c : {&other_session, &other_key}) {
    SignalValues<double> v{};
    v[kPoseTz] = 0.5;
    EncodedSample s = encode_sample(pose_message(), v, 0);
    authenticate(pose_message(), s.frames.data(), *c, 0);
    r.feed(s);
  }
  CHECK(r.completed == 0);
  CHECK(r.counters.authentication_failures == 2);
}

TEST_CASE("without_a_channel_an_authenticated_message_is_never_taken") {
  SampleAssembler<double> rx(pose_message(), 2);
  ReceiveCounters counters;
  const EncodedSample s = pose_sample(0);
  SampleEvent last = SampleEvent::pending;
  for (int f = 0; f < s.frame_count; ++f) last = rx.accept(s.frames[static_cast<std::size_t>(f)], counters);
  CHECK(last == SampleEvent::rejected);
  CHECK(counters.authentication_failures == 1);
}

TEST_CASE("a_new_session_makes_every_freshness_value_new_again") {
  Receiver r;
  r.feed(pose_sample(0, 0.1, 500));
  r.rx.start_session();
  r.feed(pose_sample(1, 0.1, 3));  // below 500, but the first of the new session
  CHECK(r.completed == 2);
  r.rx.reset();  // a watchdog reset keeps the freshness reference
  r.feed(pose_sample(2, 0.1, 2));
  CHECK(r.completed == 2);
  CHECK(r.counters.authentication_failures == 1);
}
