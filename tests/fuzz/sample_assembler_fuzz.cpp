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
//  - a single bit error in an encoded frame is always a CRC error.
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
#include "vservo/protocol/message_catalogue.hpp"
#include "vservo/protocol/message_frames.hpp"
#include "vservo/protocol/sample_assembler.hpp"

namespace {

using namespace vservo::protocol;
using vservo::fuzz::ByteReader;

void check(bool ok) {
  if (!ok) std::abort();  // libFuzzer reports the abort with the input that caused it
}

constexpr std::size_t kCounterFields = sizeof(ReceiveCounters) / sizeof(std::uint32_t);
static_assert(sizeof(ReceiveCounters) == kCounterFields * sizeof(std::uint32_t), "counters are uint32 fields only");

std::array<std::uint32_t, kCounterFields> fields(const ReceiveCounters& c) {
  return {c.frames_ok,   c.samples_ok,      c.crc_errors,    c.wrong_length, c.bad_frame_index,  c.out_of_range,
          c.counter_repeats, c.counter_jumps, c.samples_lost, c.partial_samples, c.unknown_id};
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

struct Receiver {
  explicit Receiver(const MessageSpec& message, std::uint8_t max_delta)
      : as_double(message, max_delta), as_float(message, max_delta) {}
  SampleAssembler<double> as_double;
  SampleAssembler<float> as_float;
  ReceiveCounters double_counters;
  ReceiveCounters float_counters;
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
  check(r.double_counters.samples_ok <= before[1] + 1);
  if (event == SampleEvent::complete) check_complete_sample(message, r);
}

void flip_one_bit(ByteReader& in, CanFrame& frame) {
  const unsigned bit = in.u16() % (8U * frame.length);
  frame.data[bit / 8U] = static_cast<std::uint8_t>(frame.data[bit / 8U] ^ (1U << (bit % 8U)));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // Input: the receivers' MaxDeltaCounter, then records of (message, kind, what the kind needs).
  ByteReader in(data, size);
  const auto max_delta = static_cast<std::uint8_t>(1U + in.choice(kCounterModulus - 1U));
  // One receiver pair per catalogue message, fresh for each input; they keep state across its frames.
  std::vector<Receiver> receivers;
  receivers.reserve(kMessageCount);
  std::transform(std::begin(kMessages), std::end(kMessages), std::back_inserter(receivers),
                 [max_delta](const MessageSpec& message) { return Receiver(message, max_delta); });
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
      for (std::size_t r = 0; r < receivers.size(); ++r) feed(kMessages[r], receivers[r], frame);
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
      const EncodedSample sample = encode_sample(message, fuzzed_values(in, message), counter);
      check(sample.status == FrameStatus::ok);
      for (std::uint8_t k = 0; k < sample.frame_count; ++k) feed(message, receivers[m], sample.frames[k]);
    }
  }
  return 0;
}
