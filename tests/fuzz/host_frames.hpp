// The frames a host puts on the bus for one sample of a message the controller receives, built by
// the host's encoder from signal values and authenticated as the host's link does (docs/protocol.md,
// "Authentication"). The controller fuzzer builds every encoded frame here and nowhere else: when
// the protocol adds to what a sample travels as, this class is the one to change.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "vservo/protocol/e2e_protection.hpp"
#include "vservo/protocol/message_catalogue.hpp"
#include "vservo/protocol/message_frames.hpp"
#include "vservo/protocol/message_spec.hpp"
#include "vservo/protocol/sample_authentication.hpp"

namespace vservo::fuzz {

class HostFrames {
 public:
  explicit HostFrames(const protocol::AesKey& key) : channel_(key) {}

  // A new session of the controller's: every stream's freshness starts at 0 again.
  void start_session(std::uint32_t session) {
    channel_.set_session(session);
    freshness_.fill(0);
  }

  // status is not ok (and no frame is given) when a value is outside its signal's range. The
  // freshness value is the stream's next one plus `skip` (0: the next; a repeat is a skip of
  // 2^32 - 1), and a wrong MAC when `forge` (a sender without the key).
  protocol::EncodedSample frames(protocol::MessageIndex index, const protocol::SignalValues<double>& values,
                                 std::uint8_t counter, std::uint32_t skip, bool forge) {
    const protocol::MessageSpec& message = protocol::message(index);
    protocol::EncodedSample sample = protocol::encode_sample(message, values, counter);
    if (sample.status != protocol::FrameStatus::ok || message.authentication == protocol::Authentication::none) {
      return sample;
    }
    std::uint32_t& next = freshness_[static_cast<std::size_t>(index)];
    const std::uint32_t freshness = next + skip;
    next = freshness + 1U;
    authenticate(message, sample.frames.data(), channel_, freshness);
    if (forge) {
      protocol::CanFrame& authenticator = sample.frames[static_cast<std::size_t>(sample.frame_count - 1)];
      authenticator.data[protocol::kMacStart / 8U] ^= 0x01U;
      protocol::protect_frame(authenticator);
    }
    return sample;
  }

 private:
  protocol::SecureChannel channel_;
  std::array<std::uint32_t, protocol::kMessageCount> freshness_{};
};

}  // namespace vservo::fuzz
