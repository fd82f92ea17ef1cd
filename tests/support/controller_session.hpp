// The controller's side of the session handshake, for tests whose other end is not a controller:
// answers a link's SessionRequest with an authentic announcement and keeps a channel in that
// session, so the test can decode what the link then sends (docs/protocol.md, "Authentication").
#pragma once

#include <catch2/catch.hpp>

#include "test_key.hpp"
#include "vservo/hal/loopback_bus.hpp"
#include "vservo/host/controller_link.hpp"
#include "vservo/protocol/message_frames.hpp"
#include "vservo/protocol/sample_authentication.hpp"

namespace vservo::test {

class ControllerSession {
 public:
  explicit ControllerSession(std::uint32_t session = 0x5E55104EU, const protocol::AesKey& key = kTestKey)
      : channel_(key) {
    channel_.set_session(session);
  }

  // Opens `link`'s session: its request goes out (and is dropped from `controller`'s queue), the
  // announcement comes back.
  void open(ControllerLink& link, hal::LoopbackNode& controller) {
    constexpr std::uint32_t kNonce = 0xA11CE5U;
    REQUIRE(link.open_session(kNonce).ok());
    hal::ReceivedFrame dropped;
    while (controller.receive(dropped)) {
    }
    using namespace protocol;
    SignalValues<double> v{};
    v[kAnnounceSessionLow] = channel_.session() & 0xFFFFU;
    v[kAnnounceSessionHigh] = channel_.session() >> 16U;
    v[kAnnounceNonceLow] = kNonce & 0xFFFFU;
    v[kAnnounceNonceHigh] = kNonce >> 16U;
    const MessageSpec& spec = message(kSessionAnnounce);
    EncodedSample sample = encode_sample(spec, v, 0);
    REQUIRE(sample.status == FrameStatus::ok);
    authenticate(spec, sample.frames.data(), channel_, 0);
    for (int f = 0; f < sample.frame_count; ++f) controller.send(sample.frames[static_cast<std::size_t>(f)]);
    link.poll();
    REQUIRE(link.session_state() == SessionState::established);
  }

  const protocol::SecureChannel& channel() const { return channel_; }

 private:
  protocol::SecureChannel channel_;
};

}  // namespace vservo::test
