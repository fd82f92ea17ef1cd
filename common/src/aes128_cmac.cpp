#include "vservo/protocol/aes128_cmac.hpp"

namespace vservo::protocol {

namespace {

std::uint8_t xor_bytes(std::uint8_t a, std::uint8_t b) {
  return static_cast<std::uint8_t>(static_cast<unsigned>(a) ^ static_cast<unsigned>(b));
}

// RFC 4493 §2.3: doubling in GF(2^128) — shift left by one bit, XOR R_128 = 0x87 into the last
// byte when the shifted-out bit was set.
std::array<std::uint8_t, 16> doubled(const std::array<std::uint8_t, 16>& block) {
  std::array<std::uint8_t, 16> out{};
  for (std::size_t k = 0; k < 16; ++k) {
    const unsigned next = k + 1 < 16 ? block[k + 1] : 0U;
    out[k] = static_cast<std::uint8_t>((static_cast<unsigned>(block[k]) << 1U) | (next >> 7U));
  }
  if ((static_cast<unsigned>(block[0]) & 0x80U) != 0U) out[15] = xor_bytes(out[15], 0x87U);
  return out;
}

}  // namespace

Aes128Cmac::Aes128Cmac(const AesKey& key) : key_(key) { rekey(); }

Aes128Cmac::~Aes128Cmac() {
  mbedtls_aes_free(&aes_);
  key_.fill(0);
  k1_.fill(0);
  k2_.fill(0);
}

Aes128Cmac::Aes128Cmac(const Aes128Cmac& other) : key_(other.key_) { rekey(); }

Aes128Cmac::Aes128Cmac(Aes128Cmac&& other) noexcept : key_(other.key_) { rekey(); }

Aes128Cmac& Aes128Cmac::operator=(Aes128Cmac&& other) noexcept { return *this = static_cast<const Aes128Cmac&>(other); }

Aes128Cmac& Aes128Cmac::operator=(const Aes128Cmac& other) {
  if (this != &other) {
    mbedtls_aes_free(&aes_);
    key_ = other.key_;
    rekey();
  }
  return *this;
}

void Aes128Cmac::rekey() {
  mbedtls_aes_init(&aes_);
  // 128 bits is a key size mbedtls_aes_setkey_enc always accepts: it cannot fail here.
  static_cast<void>(mbedtls_aes_setkey_enc(&aes_, key_.data(), 128));
  Block l{};
  encrypt(l);  // L = AES_K(0^128)
  k1_ = doubled(l);
  k2_ = doubled(k1_);
  start();
}

void Aes128Cmac::encrypt(Block& block) const {
  // The block encryption alone (CMAC never decrypts): mbedtls_aes_crypt_ecb would link the
  // decryption and its tables too, 2.3 KiB of flash for nothing. It cannot fail with a set key
  // (Mbed TLS returns 0 for the software implementation; only hardware alternatives report errors).
  static_cast<void>(mbedtls_internal_aes_encrypt(&aes_, block.data(), block.data()));
}

void Aes128Cmac::start() {
  state_.fill(0);
  pending_.fill(0);
  pending_length_ = 0;
}

void Aes128Cmac::update(const std::uint8_t* data, std::size_t length) {
  for (std::size_t k = 0; k < length; ++k) {
    if (pending_length_ == pending_.size()) {  // a full block and more to come: it is not the last
      for (std::size_t b = 0; b < state_.size(); ++b) state_[b] = xor_bytes(state_[b], pending_[b]);
      encrypt(state_);
      pending_length_ = 0;
    }
    pending_[pending_length_++] = data[k];
  }
}

CmacTag Aes128Cmac::finish() {
  // RFC 4493 §2.4 steps 4-6: a complete last block takes K1; an incomplete (or empty) one is padded
  // with 10…0 and takes K2.
  const bool complete = pending_length_ == pending_.size();
  if (!complete) {
    pending_[pending_length_] = 0x80U;
    for (std::size_t b = pending_length_ + 1; b < pending_.size(); ++b) pending_[b] = 0;
  }
  const Block& subkey = complete ? k1_ : k2_;
  for (std::size_t b = 0; b < state_.size(); ++b) {
    state_[b] = xor_bytes(xor_bytes(state_[b], pending_[b]), subkey[b]);
  }
  encrypt(state_);
  const CmacTag tag = state_;
  start();
  return tag;
}

}  // namespace vservo::protocol
