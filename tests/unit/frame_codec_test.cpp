// Round trip of every catalogue message through its frames, at random values and at the range
// ends, and every encoder and decoder refusal. The round trip holds to half a quantisation step
// (the encoder rounds to the nearest code).
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>

#include "vservo/protocol/message_catalogue.hpp"
#include "vservo/protocol/message_frames.hpp"
#include "vservo/protocol/sample_assembler.hpp"
#include "vservo/protocol/sample_authentication.hpp"

using namespace vservo::protocol;

namespace {

SignalValues<double> random_values(const MessageSpec& m, std::mt19937& rng) {
  SignalValues<double> v{};
  for (int k = 0; k < m.signal_count; ++k) {
    const SignalSpec& s = m.signals[k];
    if (s.role != SignalRole::value) continue;
    std::uniform_real_distribution<double> u(s.minimum, s.maximum);
    v[static_cast<std::size_t>(k)] = s.factor == 1.0 ? std::round(u(rng)) : u(rng);
  }
  return v;
}

SignalValues<double> range_end_values(const MessageSpec& m, bool maximum) {
  SignalValues<double> v{};
  for (int k = 0; k < m.signal_count; ++k) {
    v[static_cast<std::size_t>(k)] = maximum ? m.signals[k].maximum : m.signals[k].minimum;
  }
  return v;
}

// Feeds the frames to a fresh receiver; returns the event of the last frame.
SampleEvent receive(const EncodedSample& sample, SampleAssembler<double>& rx,
                    ReceiveCounters& counters) {
  SampleEvent event = SampleEvent::rejected;
  for (int f = 0; f < sample.frame_count; ++f) event = rx.accept(sample.frames[static_cast<std::size_t>(f)], counters);
  return event;
}

void check_round_trip(const MessageSpec& m, const SignalValues<double>& values, std::uint8_t counter) {
  INFO(m.name);
  EncodedSample sample = encode_sample(m, values, counter);
  REQUIRE(sample.status == FrameStatus::ok);
  REQUIRE(sample.frame_count == m.frame_count);
  SecureChannel channel(AesKey{7, 7, 7});
  channel.set_session(0x00C0FFEEU);
  if (m.authenticated()) authenticate(m, sample.frames.data(), channel, 1);
  SampleAssembler<double> rx(m, 1, &channel);
  ReceiveCounters counters;
  REQUIRE(receive(sample, rx, counters) == SampleEvent::complete);
  REQUIRE(rx.counter() == counter);
  for (int k = 0; k < m.signal_count; ++k) {
    const SignalSpec& s = m.signals[k];
    if (s.role != SignalRole::value) continue;
    INFO(s.name);
    CHECK(std::abs(rx.values()[static_cast<std::size_t>(k)] - values[static_cast<std::size_t>(k)]) <= 0.5 * s.factor);
  }
}

}  // namespace

TEST_CASE("every_message_round_trips_random_values") {
  std::mt19937 rng(7);
  for (const MessageSpec& m : kMessages) {
    for (int trial = 0; trial < 50; ++trial) {
      check_round_trip(m, random_values(m, rng), static_cast<std::uint8_t>(trial % 16));
    }
  }
}

TEST_CASE("every_message_round_trips_its_range_ends") {
  for (const MessageSpec& m : kMessages) {
    check_round_trip(m, range_end_values(m, false), 0);
    check_round_trip(m, range_end_values(m, true), 15);
  }
}

TEST_CASE("encode_frame_refuses_values_it_cannot_carry") {
  const MessageSpec& m = message(kCameraVelocity);
  SignalValues<double> v{};
  CanFrame frame;
  v[kVx] = std::numeric_limits<double>::quiet_NaN();
  CHECK(encode_frame(m, 0, v, 0, frame) == FrameStatus::not_finite);
  v[kVx] = std::numeric_limits<double>::infinity();
  CHECK(encode_frame(m, 0, v, 0, frame) == FrameStatus::not_finite);
  v[kVx] = m.signals[kVx].maximum + m.signals[kVx].factor;  // one step past the end: refused, never clipped
  CHECK(encode_frame(m, 0, v, 0, frame) == FrameStatus::out_of_range);
  v[kVx] = 0.0;
  CHECK(encode_frame(m, m.frame_count, v, 0, frame) == FrameStatus::bad_frame_index);
  CHECK(encode_frame(m, -1, v, 0, frame) == FrameStatus::bad_frame_index);
  CHECK(encode_frame(m, 0, v, 0, frame) == FrameStatus::ok);
}

TEST_CASE("decode_frame_refuses_wrong_id_length_crc_index_and_range") {
  const MessageSpec& m = message(kObjectPose);
  SignalValues<double> v{};
  v[kPoseInlierRatio] = 0.5;
  CanFrame good;
  REQUIRE(encode_frame(m, 3, v, 4, good) == FrameStatus::ok);
  SignalValues<double> out{};
  REQUIRE(decode_frame(m, good, out).status == FrameStatus::ok);
  CHECK(out[kPoseInlierRatio] == Approx(0.5).margin(1e-4));

  CanFrame wrong_id = good;
  wrong_id.id = 0x111;
  CHECK(decode_frame(m, wrong_id, out).status == FrameStatus::wrong_id);
  CanFrame short_frame = good;
  short_frame.length = 7;
  protect_frame(short_frame);
  CHECK(decode_frame(m, short_frame, out).status == FrameStatus::wrong_length);
  CanFrame bad_crc = good;
  bad_crc.data[5] = static_cast<std::uint8_t>(bad_crc.data[5] ^ 0x10);
  CHECK(decode_frame(m, bad_crc, out).status == FrameStatus::crc_error);
  CanFrame bad_index = good;
  write_bits(bad_index.data, 12, 4, 9);  // frame 9 of a 4-frame message
  protect_frame(bad_index);
  CHECK(decode_frame(m, bad_index, out).status == FrameStatus::bad_frame_index);
  CanFrame bad_ratio = good;
  write_bits(bad_ratio.data, 16, 16, 20000);  // inlier ratio 2.0, outside [0, 1]
  protect_frame(bad_ratio);
  SignalValues<double> untouched{};
  untouched[kPoseInlierRatio] = 0.25;
  CHECK(decode_frame(m, bad_ratio, untouched).status == FrameStatus::out_of_range);
  CHECK(untouched[kPoseInlierRatio] == 0.25);  // nothing written from a rejected frame

  const MessageSpec& command = message(kControllerCommand);
  CanFrame bad_code;
  SignalValues<double> c{};
  c[kCommandCode] = 1;
  REQUIRE(encode_frame(command, 0, c, 0, bad_code) == FrameStatus::ok);
  bad_code.data[2] = 9;  // no such command
  protect_frame(bad_code);
  CHECK(decode_frame(command, bad_code, c).status == FrameStatus::out_of_range);
}
