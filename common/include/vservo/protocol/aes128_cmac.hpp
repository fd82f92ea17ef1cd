// AES-128-CMAC (RFC 4493, NIST SP 800-38B): the message authentication code of the bus's
// authenticated frames (docs/protocol.md, "Authentication"). The block cipher is Mbed TLS's AES
// (Debian's libmbedcrypto on the host; the same library's aes.c compiled for the cross builds);
// only the CMAC mode — subkeys, padding, CBC chaining — is here, tested against RFC 4493's vectors
// and against Mbed TLS's own mbedtls_cipher_cmac. No heap, no exceptions: fit for the firmware.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include <mbedtls/aes.h>

namespace vservo::protocol {

using AesKey = std::array<std::uint8_t, 16>;
using CmacTag = std::array<std::uint8_t, 16>;

class Aes128Cmac {
 public:
  explicit Aes128Cmac(const AesKey& key);
  ~Aes128Cmac();
  // A copy keys its own cipher context: Mbed TLS's context points into itself, so a byte copy of
  // it would encrypt with the other object's round keys.
  Aes128Cmac(const Aes128Cmac& other);
  Aes128Cmac& operator=(const Aes128Cmac& other);
  // Moving is copying, for the same reason.
  Aes128Cmac(Aes128Cmac&& other) noexcept;
  Aes128Cmac& operator=(Aes128Cmac&& other) noexcept;

  // Incremental use: start(), update() any number of times, finish().
  void start();
  void update(const std::uint8_t* data, std::size_t length);
  CmacTag finish();

  CmacTag compute(const std::uint8_t* data, std::size_t length) {
    start();
    update(data, length);
    return finish();
  }

 private:
  using Block = std::array<std::uint8_t, 16>;
  void rekey();
  void encrypt(Block& block) const;

  AesKey key_;
  mutable mbedtls_aes_context aes_{};
  Block k1_{};  // RFC 4493 §2.3 subkeys: the last block is XORed with K1 when complete,
  Block k2_{};  // with K2 after 10…0 padding
  Block state_{};
  Block pending_{};  // the newest block, held back: only finish() knows whether it is the last
  std::size_t pending_length_ = 0;
};

}  // namespace vservo::protocol
