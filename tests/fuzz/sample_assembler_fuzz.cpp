// libFuzzer target of the frame decoder and the sample assembler (docs/protocol.md, "Receiving"):
// a sequence of frames — raw (any identifier, length 0…8, any bytes), encoded from fuzzed values,
// whole samples, or encoded and then hit by one bit error — fed to a SampleAssembler<double> and a
// SampleAssembler<float> of every catalogue message. Asserted (abort otherwise):
//  - the counters only grow; a frame the decoder refuses raises exactly one of them by one;
//    `complete` is returned exactly when samples_ok grows;
//  - the double and float receivers agree on every event and counter, and the float values are
//    the double ones rounded (the range checks are done in double for both);
//  - every value of a complete sample is finite and inside its SignalSpec range, and encodes again
//    to a sample that decodes to the same values (what a receiver accepts, a sender can say);
//  - a single bit error in an encoded frame is always a CRC error;
//  - the receivers check authenticators with the key in a fuzzed session: a whole sample sent
//    with a wrong MAC is never the sample completed (one of its frames may complete an earlier
//    sample with the same counter) and counts at most one authentication failure, and, in an input
//    of encoded frames only, no more samples of an authenticated message complete than were sent
//    with the key (raw frames may be authentic: the seeds' are real traffic of that key).
// Built with clang by scripts/fuzz.sh (the CTest test sample_assembler_fuzz runs it for 30 s).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <iterator>
#include <vector>

#include "byte_reader.hpp"
#include "check.hpp"
#include "vservo/protocol/e2e_protection.hpp"
#include "vservo/protocol/message_catalogue.hpp"
#include "vservo/protocol/message_frames.hpp"
#include "vservo/protocol/sample_assembler.hpp"
#include "vservo/protocol/sample_authentication.hpp"

namespace {

using namespace vservo::protocol;
using vservo::fuzz::ByteReader;

using vservo::fuzz::check;

constexpr std::size_t kCounterFields = sizeof(ReceiveCounters) / sizeof(std::uint32_t);
static_assert(sizeof(ReceiveCounters) == kCounterFields * sizeof(std::uint32_t), "counters are uint32 fields only");

std::array<std::uint32_t, kCounterFields> fields(const ReceiveCounters& c) {
  return {c.frames_ok,       c.samples_ok,      c.crc_errors,      c.wrong_length,
          c.bad_frame_index, c.out_of_range,    c.counter_repeats, c.counter_jumps,
          c.samples_lost,    c.partial_samples, c.unknown_id,      c.authentication_failures};
}

// The rejections a frame can get from the decoder alone (before any sample logic).
std::uint32_t decoder_rejections(const ReceiveCounters& c) {
  return c.crc_errors + c.wrong_length + c.bad_frame_index + c.out_of_range + c.unknown_id;
}

// A value inside the signal's range from a fuzzed raw code: the code itself when it decodes, else
// the range's maximum (so that most fuzzed samples are encodable and reach the sample logic).
double value_from_code(const SignalSpec& signal, std::uint64_t code) {
  const PhysicalSignal<double> decoded = decode_signal<double>(signal, code);
  return decoded.status == SignalStatus::ok ? decoded.value : signal.maximum;
}

SignalValues<double> fuzzed_values(ByteReader& in, const MessageSpec& message) {
  SignalValues<double> values{};
  for (std::uint8_t k = 0; k < message.signal_count; ++k) {
    const SignalSpec& signal = message.signals[k];
    if (signal.role == SignalRole::value) values[k] = value_from_code(signal, in.u64());
  }
  return values;
}

template <typename S>
bool inside_range(const SignalSpec& signal, S value) {
  // The bounds rounded as the value was: a float receiver rounds an in-range double to the nearest
  // float, which may be the rounded bound itself.
  return std::isfinite(value) && value >= static_cast<S>(signal.minimum) && value <= static_cast<S>(signal.maximum);
}

// The key of the fuzzed installation (any non-zero key: the harness is both ends).
constexpr AesKey kKey = {0x5f, 0x3a, 0x9c, 0x0e, 0x71, 0xb2, 0xd4, 0x8f,
                         0xa6, 0xe0, 0x1c, 0x93, 0x2d, 0x7b, 0x58, 0xe4};

struct Receiver {
  Receiver(const MessageSpec& message, std::uint8_t max_delta, const SecureChannel& channel)
      : as_double(message, max_delta, &channel), as_float(message, max_delta, &channel) {}
  SampleAssembler<double> as_double;
  SampleAssembler<float> as_float;
  ReceiveCounters double_counters;
  ReceiveCounters float_counters;
  std::uint32_t next_freshness = 0;  // the sender's
  std::uint32_t authentic_samples_sent = 0;
  bool raw_frames_fed = false;
};

void check_complete_sample(const MessageSpec& message, const Receiver& r) {
  const SignalValues<double>& d = r.as_double.values();
  const SignalValues<float>& f = r.as_float.values();
  for (std::uint8_t k = 0; k < message.signal_count; ++k) {
    const SignalSpec& signal = message.signals[k];
    if (signal.role != SignalRole::value) continue;
    check(inside_range(signal, d[k]));
    check(inside_range(signal, f[k]));
    check(f[k] == static_cast<float>(d[k]));
  }
  const EncodedSample again = encode_sample(message, d, r.as_double.counter());
  check(again.status == FrameStatus::ok && again.frame_count == message.frame_count);
  SignalValues<double> decoded{};
  for (std::uint8_t k = 0; k < again.frame_count; ++k) {
    check(decode_frame(message, again.frames[k], decoded).status == FrameStatus::ok);
  }
  for (std::uint8_t k = 0; k < message.signal_count; ++k) {
    if (message.signals[k].role == SignalRole::value) check(decoded[k] == d[k]);
  }
}

void feed(const MessageSpec& message, Receiver& r, const CanFrame& frame) {
  const auto before = fields(r.double_counters);
  const std::uint32_t rejections_before = decoder_rejections(r.double_counters);
  const SampleEvent event = r.as_double.accept(frame, r.double_counters);
  const SampleEvent float_event = r.as_float.accept(frame, r.float_counters);
  const auto after = fields(r.double_counters);
  check(event == float_event);
  check(after == fields(r.float_counters));
  for (std::size_t k = 0; k < kCounterFields; ++k) check(after[k] >= before[k]);
  const bool decoded = r.double_counters.frames_ok == before[0] + 1;
  if (!decoded) {
    check(event == SampleEvent::rejected);
    check(decoder_rejections(r.double_counters) == rejections_before + 1);
    std::uint32_t total_before = 0;
    std::uint32_t total_after = 0;
    for (std::size_t k = 0; k < kCounterFields; ++k) {
      total_before += before[k];
      total_after += after[k];
    }
    check(total_after == total_before + 1);
  } else {
    check(after[0] == before[0] + 1);
    check(decoder_rejections(r.double_counters) == rejections_before);
  }
  check((event == SampleEvent::complete) == (r.double_counters.samples_ok == before[1] + 1));
  if (message.authenticated() && !r.raw_frames_fed) check(r.double_counters.samples_ok <= r.authentic_samples_sent);
  check(r.double_counters.samples_ok <= before[1] + 1);
  if (event == SampleEvent::complete) check_complete_sample(message, r);
}

// Authenticates a whole sample as its sender would: the next freshness value, or a repeated or
// skipped one; or with a wrong MAC (returns true then: a forgery).
bool authenticate_fuzzed(ByteReader& in, const MessageSpec& message, EncodedSample& sample,
                         const SecureChannel& channel, Receiver& r) {
  const unsigned how = in.choice(8);
  const std::uint32_t skip = how == 6 ? UINT32_MAX : how == 7 ? 1U + in.u32() % 70000U : 0U;
  const std::uint32_t freshness = r.next_freshness + skip;
  r.next_freshness = freshness + 1U;
  authenticate(message, sample.frames.data(), channel, freshness);
  if (in.choice(4) != 3) {
    ++r.authentic_samples_sent;
    return false;
  }
  CanFrame& authenticator = sample.frames[static_cast<std::size_t>(sample.frame_count - 1)];
  authenticator.data[kMacStart / 8U + in.choice(kMacBits / 8U)] ^= static_cast<std::uint8_t>(1U + in.choice(255));
  protect_frame(authenticator);
  return true;
}

// Whether the sample the assembler completed last is made of exactly these frames' payloads.
bool is_this_sample(const SampleAssembler<double>& assembler, const EncodedSample& sample) {
  for (std::uint8_t k = 0; k < sample.frame_count; ++k) {
    if (assembler.payloads()[k] != sample.frames[k].data) return false;
  }
  return true;
}

void flip_one_bit(ByteReader& in, CanFrame& frame) {
  const unsigned bit = in.u16() % (8U * frame.length);
  frame.data[bit / 8U] = static_cast<std::uint8_t>(frame.data[bit / 8U] ^ (1U << (bit % 8U)));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // Input: the receivers' MaxDeltaCounter and session, then records of (message, kind, what the kind needs).
  ByteReader in(data, size);
  const auto max_delta = static_cast<std::uint8_t>(1U + in.choice(kCounterModulus - 1U));
  SecureChannel channel(kKey);
  channel.set_session(static_cast<std::uint32_t>(in.u64()));
  // One receiver pair per catalogue message, fresh for each input; they keep state across its frames.
  std::vector<Receiver> receivers;
  receivers.reserve(kMessageCount);
  std::transform(std::begin(kMessages), std::end(kMessages), std::back_inserter(receivers),
                 [max_delta, &channel](const MessageSpec& message) { return Receiver(message, max_delta, channel); });
  std::array<std::uint8_t, kMessageCount> next_counter_of{};

  while (!in.empty()) {
    const unsigned m = in.choice(kMessageCount);
    const MessageSpec& message = kMessages[m];
    const unsigned kind = in.choice(4);
    if (kind == 0) {  // a raw frame, usually on the message's identifier
      CanFrame frame;
      frame.id = in.flag() ? static_cast<std::uint16_t>(in.u16() & kMaxStandardId) : message.id;
      frame.length = static_cast<std::uint8_t>(in.choice(kMaxClassicLength + 1U));
      for (std::uint8_t k = 0; k < frame.length; ++k) frame.data[k] = in.byte();
      for (std::size_t r = 0; r < receivers.size(); ++r) {
        receivers[r].raw_frames_fed = true;
        feed(kMessages[r], receivers[r], frame);
      }
    } else if (kind == 1 || kind == 3) {  // one encoded frame of any index and counter
      const auto index = static_cast<int>(in.choice(message.frame_count));
      const auto counter = static_cast<std::uint8_t>(in.choice(kCounterModulus));
      CanFrame frame;
      check(encode_frame(message, index, fuzzed_values(in, message), counter, frame) == FrameStatus::ok);
      if (kind == 3) {
        flip_one_bit(in, frame);
        ReceiveCounters counters;
        SampleAssembler<double> fresh(message, max_delta);
        check(fresh.accept(frame, counters) == SampleEvent::rejected && counters.crc_errors == 1);
      }
      feed(message, receivers[m], frame);
    } else {  // a whole sample, its counter a fuzzed step from the previous one
      const auto step = static_cast<std::uint8_t>(in.choice(kCounterModulus));
      const auto counter = static_cast<std::uint8_t>((next_counter_of[m] + step) % kCounterModulus);
      next_counter_of[m] = next_counter(counter);
      EncodedSample sample = encode_sample(message, fuzzed_values(in, message), counter);
      check(sample.status == FrameStatus::ok);
      const bool forged = message.authenticated() && authenticate_fuzzed(in, message, sample, channel, receivers[m]);
      const std::uint32_t failures_before = receivers[m].double_counters.authentication_failures;
      bool forgery_taken = false;
      for (std::uint8_t k = 0; k < sample.frame_count; ++k) {
        const std::uint32_t ok_before = receivers[m].double_counters.samples_ok;
        feed(message, receivers[m], sample.frames[k]);
        // A frame of this sample may complete an earlier one with the same counter (whose other
        // frames, its authenticator among them, came before): that is the earlier sample, its own
        // MAC checked. The forgery is taken only if the completed sample is these frames.
        const bool completed = receivers[m].double_counters.samples_ok != ok_before;
        forgery_taken = forgery_taken || (completed && is_this_sample(receivers[m].as_double, sample));
      }
      if (forged) {
        check(!forgery_taken);
        check(receivers[m].double_counters.authentication_failures <= failures_before + 1);
      }
    }
  }
  return 0;
}
