// Reassembly and validation of the samples of one catalogue message at a receiver. A sample is
// delivered only when every frame of it arrived with a good CRC, the same alive counter, each frame
// index once, every signal in range — its authenticator checked out, for an authenticated
// message (sample_authentication.hpp) — and its counter passed the E2E check against the previous
// sample. Every rejection is counted by kind (libcanard-style named counters, no exceptions).
#pragma once

#include <array>
#include <cstdint>

#include "vservo/protocol/e2e_protection.hpp"
#include "vservo/protocol/frame_codec.hpp"
#include "vservo/protocol/message_spec.hpp"
#include "vservo/protocol/sample_authentication.hpp"

namespace vservo::protocol {

// Saturating counters of what a receiver rejected (and accepted), by kind.
struct ReceiveCounters {
  std::uint32_t frames_ok = 0;
  std::uint32_t samples_ok = 0;
  std::uint32_t crc_errors = 0;
  std::uint32_t wrong_length = 0;
  std::uint32_t bad_frame_index = 0;
  std::uint32_t out_of_range = 0;
  std::uint32_t counter_repeats = 0;
  std::uint32_t counter_jumps = 0;
  std::uint32_t samples_lost = 0;     // samples skipped by an accepted counter step of 2 … max_delta
  std::uint32_t partial_samples = 0;  // dropped incomplete, or with a frame index twice
  std::uint32_t unknown_id = 0;       // kept here for the receiver that routes by identifier
  std::uint32_t authentication_failures = 0;  // complete samples whose MAC or freshness failed
};

inline void count(std::uint32_t& counter) {
  if (counter != UINT32_MAX) ++counter;
}

enum class SampleEvent : std::uint8_t { pending, complete, rejected };

template <typename S>
class SampleAssembler {
 public:
  // An authenticated message needs the channel that checks it; without one its samples are all
  // refused (counted as authentication failures), never taken unchecked.
  SampleAssembler(const MessageSpec& message, std::uint8_t max_counter_delta, const SecureChannel* channel = nullptr)
      : message_(&message), channel_(channel), monitor_(max_counter_delta) {}

  // Feeds one frame of this message's identifier.
  SampleEvent accept(const CanFrame& frame, ReceiveCounters& counters) {
    const DecodedFrame<S> decoded = decode_frame(*message_, frame, working_);
    if (decoded.status != FrameStatus::ok) {
      count_rejection(decoded.status, counters);
      return SampleEvent::rejected;
    }
    count(counters.frames_ok);
    if (phase_ != Phase::idle && decoded.counter != sample_counter_) {
      if (phase_ == Phase::collecting) count(counters.partial_samples);
      phase_ = Phase::idle;
    }
    if (phase_ == Phase::idle) {
      phase_ = Phase::collecting;
      sample_counter_ = decoded.counter;
      received_mask_ = 0;
    }
    if (phase_ == Phase::discarding) return SampleEvent::rejected;
    const auto bit = static_cast<std::uint16_t>(1U << static_cast<unsigned>(decoded.frame_index));
    if ((received_mask_ & bit) != 0) {
      count(counters.partial_samples);
      phase_ = Phase::discarding;
      return SampleEvent::rejected;
    }
    received_mask_ = static_cast<std::uint16_t>(received_mask_ | bit);
    payloads_[static_cast<std::size_t>(decoded.frame_index)] = frame.data;
    if (received_mask_ != full_mask()) return SampleEvent::pending;
    phase_ = Phase::idle;
    if (message_->authenticated() && !authentic()) {
      count(counters.authentication_failures);
      return SampleEvent::rejected;
    }
    return check_counter(counters);
  }

  // The values of the last complete sample (valid after accept returned complete, until the next
  // frame is fed).
  const SignalValues<S>& values() const { return working_; }
  // The payloads of the last complete sample's frames, by frame index: its integer codes, for a
  // decoder that takes them without the physical values (normalised_moment_codec.hpp).
  const Payload* payloads() const { return payloads_.data(); }
  std::uint8_t counter() const { return sample_counter_; }
  const MessageSpec& message() const { return *message_; }

  // Forget the sample in progress and the counter reference (after a watchdog expiry). The
  // freshness reference stays: within a session, no sample is ever fresh twice.
  void reset() {
    phase_ = Phase::idle;
    received_mask_ = 0;
    monitor_.reset();
  }
  // A new session: every freshness value is new again.
  void start_session() {
    reset();
    freshness_.reset();
  }
  // A session joined while it runs (an arm node, docs/protocol.md "Arm nodes"): only samples from
  // freshness value `first` on are new.
  void join_session(std::uint32_t first) {
    start_session();
    if (first > 0) freshness_.accept(first - 1U);
  }

 private:
  enum class Phase : std::uint8_t { idle, collecting, discarding };

  bool authentic() {
    std::uint32_t freshness = 0;
    if (channel_ == nullptr || !verify(*message_, payloads_.data(), *channel_, freshness_, freshness)) return false;
    if (message_->authentication == Authentication::session) freshness_.accept(freshness);
    return true;
  }

  std::uint16_t full_mask() const { return static_cast<std::uint16_t>((1U << message_->frame_count) - 1U); }

  SampleEvent check_counter(ReceiveCounters& counters) {
    switch (monitor_.check(sample_counter_)) {
      case CounterCheck::repeated: count(counters.counter_repeats); return SampleEvent::rejected;
      case CounterCheck::wrong_sequence: count(counters.counter_jumps); return SampleEvent::rejected;
      case CounterCheck::ok_some_lost: count(counters.samples_lost); break;
      case CounterCheck::initial:
      case CounterCheck::ok: break;
    }
    count(counters.samples_ok);
    return SampleEvent::complete;
  }

  static void count_rejection(FrameStatus status, ReceiveCounters& counters) {
    switch (status) {
      case FrameStatus::crc_error: count(counters.crc_errors); break;
      case FrameStatus::wrong_length: count(counters.wrong_length); break;
      case FrameStatus::bad_frame_index: count(counters.bad_frame_index); break;
      case FrameStatus::out_of_range:
      case FrameStatus::not_finite: count(counters.out_of_range); break;
      case FrameStatus::wrong_id: count(counters.unknown_id); break;
      case FrameStatus::ok: break;
    }
  }

  const MessageSpec* message_;
  const SecureChannel* channel_;
  AliveCounterMonitor monitor_;
  FreshnessWindow freshness_;
  std::array<Payload, kMaxFramesPerMessage> payloads_{};  // the sample's frames' data, for its MAC
  SignalValues<S> working_{};
  Phase phase_ = Phase::idle;
  std::uint8_t sample_counter_ = 0;
  std::uint16_t received_mask_ = 0;
};

}  // namespace vservo::protocol
