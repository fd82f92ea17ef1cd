// The random source of a replay: the session values the live controller drew, read back from the
// SessionAnnounce frames of its capture, in order. The captured host frames are authenticated in
// those sessions, so the replayed controller must draw the same values for its checks to pass —
// as a replayed simulation takes its recorded seed. The first draw is the boot's: a capture whose
// first announced session answers a request (a nonce other than 0) never saw the boot session, and
// that draw gets a value of its own. Past the last one it returns values the capture never had,
// and the replay then differs.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "vservo/hal/candump_log.hpp"
#include "vservo/hal/random_source.hpp"
#include "vservo/protocol/bit_field.hpp"
#include "vservo/protocol/message_catalogue.hpp"

namespace vservo::linux_port {

class CapturedSessionSource final : public hal::RandomSource {
 public:
  explicit CapturedSessionSource(const std::vector<hal::ReceivedFrame>& capture) {
    const protocol::MessageSpec& announce = protocol::message(protocol::kSessionAnnounce);
    bool first_answers_a_request = false;
    std::uint32_t session = 0;
    for (const hal::ReceivedFrame& f : capture) {
      if (f.frame.id != announce.id || f.frame.length != announce.length) continue;
      const std::uint64_t index = raw(announce, protocol::kAnnounceFrame, f.frame);
      if (index == 0U) {
        session = static_cast<std::uint32_t>(raw(announce, protocol::kAnnounceSessionLow, f.frame) |
                                             (raw(announce, protocol::kAnnounceSessionHigh, f.frame) << 16U));
      } else if (index == 1U && (sessions_.empty() || sessions_.back() != session)) {
        const std::uint64_t nonce = raw(announce, protocol::kAnnounceNonceLow, f.frame) |
                                    (raw(announce, protocol::kAnnounceNonceHigh, f.frame) << 16U);
        if (sessions_.empty()) first_answers_a_request = nonce != 0U;
        sessions_.push_back(session);
      }
    }
    if (sessions_.empty() || first_answers_a_request) sessions_.insert(sessions_.begin(), 0xB007B007U);
  }

  std::uint32_t random_u32() override {
    if (next_ < sessions_.size()) return sessions_[next_++];
    ++next_;
    return static_cast<std::uint32_t>(0xC0FFEE00U + next_);
  }

 private:
  static std::uint64_t raw(const protocol::MessageSpec& m, int signal, const protocol::CanFrame& frame) {
    const protocol::SignalSpec& s = m.signals[signal];
    return protocol::read_bits(frame.data, s.start, s.length);
  }

  std::vector<std::uint32_t> sessions_;
  std::size_t next_ = 0;
};

}  // namespace vservo::linux_port
