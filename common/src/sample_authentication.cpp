#include "vservo/protocol/sample_authentication.hpp"

namespace vservo::protocol {

namespace {

void put_u32(std::uint8_t* out, std::uint32_t value) {
  for (unsigned k = 0; k < 4; ++k) out[k] = static_cast<std::uint8_t>((value >> (8U * k)) & 0xFFU);
}

}  // namespace

std::uint32_t SecureChannel::mac(const MessageSpec& message, const Payload* payloads, std::uint32_t freshness) const {
  const std::uint32_t bound = message.authentication == Authentication::session ? session_ : 0U;
  std::uint8_t header[10] = {};
  header[0] = static_cast<std::uint8_t>(message.id & 0xFFU);
  header[1] = static_cast<std::uint8_t>(message.id >> 8U);
  put_u32(header + 2, bound);
  put_u32(header + 6, freshness);
  cmac_.start();
  cmac_.update(header, sizeof header);
  const int last = message.authenticator_frame();
  for (int f = 0; f < last; ++f) cmac_.update(payloads[f].data() + 1, message.length - 1U);
  cmac_.update(payloads[last].data() + 1, 1);
  const CmacTag tag = cmac_.finish();
  return (std::uint32_t{tag[0]} << 24U) | (std::uint32_t{tag[1]} << 16U) | (std::uint32_t{tag[2]} << 8U) |
         std::uint32_t{tag[3]};
}

void authenticate(const MessageSpec& message, CanFrame* frames, const SecureChannel& channel, std::uint32_t freshness) {
  Payload payloads[kMaxFramesPerMessage] = {};
  for (int f = 0; f < message.frame_count; ++f) payloads[f] = frames[f].data;
  CanFrame& authenticator = frames[message.authenticator_frame()];
  write_bits(authenticator.data, kFreshnessStart, kFreshnessBits, freshness & 0xFFFFU);
  write_bits(authenticator.data, kMacStart, kMacBits, channel.mac(message, payloads, freshness));
  protect_frame(authenticator);
}

bool verify(const MessageSpec& message, const Payload* payloads, const SecureChannel& channel,
            const FreshnessWindow& window, std::uint32_t& freshness) {
  const Payload& authenticator = payloads[message.authenticator_frame()];
  const auto low = static_cast<std::uint32_t>(read_bits(authenticator, kFreshnessStart, kFreshnessBits));
  const auto received = static_cast<std::uint32_t>(read_bits(authenticator, kMacStart, kMacBits));
  if (message.authentication == Authentication::handshake) {
    freshness = low;
  } else if (!window.expand(low, freshness)) {
    return false;
  }
  return channel.mac(message, payloads, freshness) == received;
}

}  // namespace vservo::protocol
