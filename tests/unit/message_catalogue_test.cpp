// The catalogue's own consistency: what a DBC reader and the bus need of it. Identifiers unique and
// standard, every signal inside the frame, no two signals of one frame sharing a bit, E2E signals
// where the frame layout says, every multiplexed frame carrying data, names unique per message,
// ranges representable in their fields.
#include <catch2/catch.hpp>

#include <cstring>
#include <set>
#include <string>

#include "vservo/protocol/message_catalogue.hpp"
#include "vservo/protocol/signal_codec.hpp"

using namespace vservo::protocol;

TEST_CASE("catalogue_identifiers_are_unique_standard_and_found") {
  std::set<unsigned> ids;
  for (const MessageSpec& m : kMessages) {
    CHECK(m.id <= kMaxStandardId);
    CHECK(ids.insert(m.id).second);
    CHECK(find_message(m.id) == &m);
    CHECK(m.length >= 2);
    CHECK(m.length <= kMaxClassicLength);
    CHECK(m.frame_count >= 1);
    CHECK(m.frame_count <= kMaxFramesPerMessage);
    CHECK(m.signal_count <= kMaxSignalsPerMessage);
  }
  CHECK(find_message(0x7FF) == nullptr);
}

TEST_CASE("catalogue_signals_fit_their_frames_without_overlap") {
  for (const MessageSpec& m : kMessages) {
    INFO(m.name);
    std::set<std::string> names;
    REQUIRE(m.signals[0].role == SignalRole::crc);
    REQUIRE(m.signals[1].role == SignalRole::counter);
    if (m.multiplexed()) REQUIRE(m.signals[2].role == SignalRole::multiplexor);  // frame_codec.hpp relies on it
    REQUIRE(std::string(m.signals[0].name).find("CRC") != std::string::npos);
    REQUIRE(std::string(m.signals[1].name).find("Counter") != std::string::npos);
    for (int frame = 0; frame < m.frame_count; ++frame) {
      std::uint64_t used = 0;
      int data_signals = 0;
      for (int k = 0; k < m.signal_count; ++k) {
        const SignalSpec& s = m.signals[k];
        INFO(s.name);
        const bool every_frame =
            s.role == SignalRole::crc || s.role == SignalRole::counter || s.role == SignalRole::multiplexor;
        const bool in_frame = every_frame || (m.multiplexed() ? s.mux == frame : true);
        if (!in_frame) continue;
        if (s.role == SignalRole::multiplexor) REQUIRE(m.multiplexed());
        // The authenticator frame carries the freshness and the MAC and nothing else.
        const bool authenticator = m.authenticated() && frame == m.authenticator_frame();
        if (!every_frame) CHECK(authenticator == (s.role == SignalRole::freshness || s.role == SignalRole::mac));
        REQUIRE(static_cast<unsigned>(s.start) + s.length <= 8U * m.length);
        const std::uint64_t bits = field_mask(s.length) << s.start;
        CHECK((used & bits) == 0);
        used |= bits;
        if (!every_frame) ++data_signals;
      }
      CHECK(data_signals > 0);
      CHECK(data_signals <= 8);  // decode_frame's scratch list
    }
    for (int k = 0; k < m.signal_count; ++k) CHECK(names.insert(m.signals[k].name).second);
  }
}

TEST_CASE("catalogue_ranges_are_representable_in_their_fields") {
  for (const MessageSpec& m : kMessages) {
    for (int k = 0; k < m.signal_count; ++k) {
      const SignalSpec& s = m.signals[k];
      INFO(m.name << "." << s.name);
      REQUIRE(s.factor > 0.0);
      REQUIRE(s.minimum <= s.maximum);
      // The range ends encode and decode back within half a step.
      for (double end : {s.minimum, s.maximum}) {
        const RawSignal raw = encode_signal(s, end);
        REQUIRE(raw.status == SignalStatus::ok);
        const PhysicalSignal<double> back = decode_signal<double>(s, raw.raw);
        REQUIRE(back.status == SignalStatus::ok);
        CHECK(std::abs(back.value - end) <= 0.5 * s.factor);
      }
      if (s.is_signed) {
        CHECK(s.minimum >= -s.factor * max_signed_code(s.length) - 0.5 * s.factor);
        CHECK(s.maximum <= s.factor * max_signed_code(s.length) + 0.5 * s.factor);
      } else {
        CHECK(s.minimum >= 0.0);
        CHECK(s.maximum <= s.factor * max_unsigned_code(s.length) + 0.5 * s.factor);
      }
    }
  }
}

#include "vservo/protocol/bus_load.hpp"

TEST_CASE("worst_case_bus_load_stays_under_30_percent_at_100_hz") {
  // docs/protocol.md: an 8-byte standard frame is 111 bits nominal, 135 with worst-case stuffing.
  CHECK(worst_case_frame_bits(8) == 135);
  CHECK(worst_case_frame_bits(0) == 55);
  // Moment servo at 100 Hz: 16 (15 and the authenticator) + 3 (CameraVelocity and its
  // authenticator) frames a step, plus the periodic messages: JointPosition (every step up to
  // 50/s, 3 frames; ArmJointPosition, from an arm node, instead of it), heartbeat (20/s),
  // TrackingStatus and JointVelocity (10/s, 2 frames), FaultCounters (1/s, 4 frames),
  // SessionAnnounce (1/s, 3 frames).
  const double moments = worst_case_bus_load(ServoMode::moments, 100.0);
  CHECK(moments == Approx((19 * 135 * 100 + 3 * 135 * 50 + 20 * 135 + 10 * 2 * 135 + 10 * 2 * 135 + 4 * 135 +
                           3 * 135) / 1e6));
  // At 20 Hz the 50 ms heartbeat and the 20 ms joint telemetry go once a step: 20 frames of the
  // heartbeat, not more.
  CHECK(worst_case_bits_per_second(ServoMode::moments, 20.0) ==
        Approx(22 * 135 * 20 + 20 * 135 + 10 * 2 * 135 + 10 * 2 * 135 + 4 * 135 + 3 * 135));
  CHECK(moments < 0.30);
  CHECK(worst_case_bus_load(ServoMode::pose, 100.0) < 0.30);
}

#include "vservo/protocol/frame_codec.hpp"
#include "vservo/protocol/message_frames.hpp"

TEST_CASE("select_mode_feed_forward_is_bit_21_and_a_frame_without_it_reads_off") {
  const MessageSpec& m = message(kSelectMode);
  CHECK(m.length == 8);  // authenticated: every frame of it as long as the authenticator
  const SignalSpec& bit = m.signals[kSelectFeedForward];
  CHECK(std::string(bit.name) == "FeedForward");
  CHECK(bit.start == 21);
  CHECK(bit.length == 1);

  SignalValues<double> v{};
  v[kSelectServoMode] = 2.0;
  v[kSelectInteraction] = 1.0;
  v[kSelectFeedForward] = 1.0;
  const EncodedSample on = encode_sample(m, v, 3);
  REQUIRE(on.status == FrameStatus::ok);
  CHECK(on.frames[0].data[2] == (2U | (1U << 5)));  // ServoMode in bits 16-19, FeedForward bit 21
  v[kSelectFeedForward] = 0.0;
  const EncodedSample off = encode_sample(m, v, 3);
  CHECK(off.frames[0].data[2] == 2U);

  // Every other byte is the same: a frame from a host that does not know the bit reads as off.
  for (std::size_t k = 3; k < m.length; ++k) CHECK(on.frames[0].data[k] == off.frames[0].data[k]);
  SignalValues<double> decoded{};
  REQUIRE(decode_frame(m, off.frames[0], decoded).status == FrameStatus::ok);
  CHECK(decoded[kSelectFeedForward] == 0.0);
  CHECK(decoded[kSelectServoMode] == 2.0);
  REQUIRE(decode_frame(m, on.frames[0], decoded).status == FrameStatus::ok);
  CHECK(decoded[kSelectFeedForward] == 1.0);
}

TEST_CASE("select_mode_moment_law_is_bit_22_and_a_frame_without_it_reads_decoupled") {
  const MessageSpec& m = message(kSelectMode);
  CHECK(m.length == 8);  // authenticated: every frame of it as long as the authenticator
  const SignalSpec& bit = m.signals[kSelectMomentLaw];
  CHECK(std::string(bit.name) == "MomentLaw");
  CHECK(bit.start == 22);
  CHECK(bit.length == 1);

  SignalValues<double> v{};
  v[kSelectServoMode] = 1.0;
  v[kSelectMomentLaw] = 1.0;
  const EncodedSample on = encode_sample(m, v, 3);
  REQUIRE(on.status == FrameStatus::ok);
  CHECK(on.frames[0].data[2] == (1U | (1U << 6)));  // ServoMode in bits 16-19, MomentLaw bit 22
  v[kSelectMomentLaw] = 0.0;
  const EncodedSample off = encode_sample(m, v, 3);
  CHECK(off.frames[0].data[2] == 1U);
  for (std::size_t k = 3; k < m.length; ++k) CHECK(on.frames[0].data[k] == off.frames[0].data[k]);
  SignalValues<double> decoded{};
  REQUIRE(decode_frame(m, off.frames[0], decoded).status == FrameStatus::ok);
  CHECK(decoded[kSelectMomentLaw] == 0.0);
  REQUIRE(decode_frame(m, on.frames[0], decoded).status == FrameStatus::ok);
  CHECK(decoded[kSelectMomentLaw] == 1.0);
  CHECK(decoded[kSelectFeedForward] == 0.0);
}

TEST_CASE("everything_the_controller_or_an_arm_acts_on_is_authenticated_and_its_telemetry_is_not") {
  for (const MessageSpec& m : kMessages) {
    INFO(m.name);
    const std::string name = m.name;
    const bool handshake = name == "SessionRequest" || name == "SessionAnnounce" || name == "ArmJoinRequest" ||
                           name == "ArmJoinAnnounce";
    if (handshake) {
      CHECK(m.authentication == Authentication::handshake);
    } else if (m.receiver == Node::controller || m.receiver == Node::arm) {
      CHECK(m.authentication == Authentication::session);
    } else {
      CHECK(m.authentication == Authentication::none);
    }
    if (!m.authenticated()) continue;
    CHECK(m.length == 8);
    CHECK(m.frame_count >= 2);
    int freshness = 0;
    int mac = 0;
    for (int k = 0; k < m.signal_count; ++k) {
      const SignalSpec& s = m.signals[k];
      if (s.role == SignalRole::freshness) {
        ++freshness;
        CHECK((s.start == 16 && s.length == 16 && s.mux == m.authenticator_frame()));
      }
      if (s.role == SignalRole::mac) {
        ++mac;
        CHECK((s.start == 32 && s.length == 32 && s.mux == m.authenticator_frame()));
      }
    }
    CHECK((freshness == 1 && mac == 1));
  }
}
