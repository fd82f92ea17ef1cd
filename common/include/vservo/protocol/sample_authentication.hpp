// Authentication of samples on the bus, AUTOSAR SecOC in spirit (docs/protocol.md,
// "Authentication"). An authenticated sample ends with an authenticator frame carrying
//   - the low 16 bits of the sample's freshness value (a counter per message, from 0 in each
//     session of the controller), and
//   - the first 4 bytes of AES-128-CMAC_K(id ‖ session ‖ freshness ‖ data frames ‖ header),
//     where id is the CAN identifier (2 bytes, little-endian), session the controller's session
//     value (4 bytes; 0 for the handshake messages), freshness the full 32-bit value, then bytes
//     1…7 of every data frame in frame order and byte 1 (counter, frame index) of the
//     authenticator.
// The receiver rebuilds the full freshness value as the smallest one above the last it accepted
// with those low bits, checks the MAC with it, and only then takes the sample (and only then does
// the alive counter see it): a forged sample changes no state. A replayed one is checked with a
// freshness value 65536 higher than the one it was made with and fails.
#pragma once

#include <cstddef>
#include <cstdint>

#include "vservo/protocol/aes128_cmac.hpp"
#include "vservo/protocol/bit_field.hpp"
#include "vservo/protocol/e2e_protection.hpp"
#include "vservo/protocol/message_spec.hpp"

namespace vservo::protocol {

inline constexpr unsigned kFreshnessStart = 16;
inline constexpr unsigned kFreshnessBits = 16;
inline constexpr unsigned kMacStart = 32;
inline constexpr unsigned kMacBits = 32;

// The key and the controller's current session, shared by every authenticated stream of a node.
class SecureChannel {
 public:
  explicit SecureChannel(const AesKey& key) : cmac_(key) {}

  void set_session(std::uint32_t session) { session_ = session; }
  std::uint32_t session() const { return session_; }

  // The truncated MAC of a sample of `message` whose frames' data (the authenticator's last) are
  // `payloads[0 … frame_count-1]`, with the given freshness value.
  std::uint32_t mac(const MessageSpec& message, const Payload* payloads, std::uint32_t freshness) const;

 private:
  mutable Aes128Cmac cmac_;
  std::uint32_t session_ = 0;
};

// Writes freshness and MAC into the authenticator (the last of `frames`) and re-stamps its CRC.
void authenticate(const MessageSpec& message, CanFrame* frames, const SecureChannel& channel, std::uint32_t freshness);

// The receiver's freshness state of one stream: the last freshness value it accepted in the
// current session.
class FreshnessWindow {
 public:
  // The full freshness value a sample with these low bits stands for: the smallest above the last
  // accepted (the sender counts up from 0 in each session). False when it would pass 2^32 (the
  // sender must start a new session before).
  bool expand(std::uint32_t low_bits, std::uint32_t& full) const {
    if (!has_last_) {
      full = low_bits;
      return true;
    }
    constexpr std::uint64_t kStep = std::uint64_t{1} << kFreshnessBits;
    std::uint64_t candidate = (std::uint64_t{last_} & ~(kStep - 1U)) | low_bits;
    if (candidate <= last_) candidate += kStep;
    if (candidate > UINT32_MAX) return false;
    full = static_cast<std::uint32_t>(candidate);
    return true;
  }
  void accept(std::uint32_t freshness) {
    last_ = freshness;
    has_last_ = true;
  }
  // A new session: every freshness value is new again.
  void reset() { has_last_ = false; }

 private:
  std::uint32_t last_ = 0;
  bool has_last_ = false;
};

// Checks a complete sample's authenticator against the channel; on success `freshness` holds the
// full value (to accept() once the sample is taken). Handshake messages carry no freshness check:
// `window` is then not consulted.
bool verify(const MessageSpec& message, const Payload* payloads, const SecureChannel& channel,
            const FreshnessWindow& window, std::uint32_t& freshness);

}  // namespace vservo::protocol
