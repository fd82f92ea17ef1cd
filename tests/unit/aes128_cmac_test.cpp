// AES-128-CMAC against RFC 4493's test vectors (§4), and against Mbed TLS's own CMAC
// (mbedtls_cipher_cmac, an independent implementation of the mode over the same AES) on random
// keys, lengths and ways of splitting the message into updates.
#include "vservo/protocol/aes128_cmac.hpp"

#include <mbedtls/cipher.h>
#include <mbedtls/cmac.h>

#include <catch2/catch.hpp>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace {

using vservo::protocol::Aes128Cmac;
using vservo::protocol::AesKey;
using vservo::protocol::CmacTag;

std::vector<std::uint8_t> hex(const std::string& text) {
  std::vector<std::uint8_t> out;
  std::string digits;
  for (char c : text) {
    if (c != ' ') digits += c;
  }
  for (std::size_t k = 0; k + 1 < digits.size(); k += 2) {
    out.push_back(static_cast<std::uint8_t>(std::stoul(digits.substr(k, 2), nullptr, 16)));
  }
  return out;
}

template <typename Array>
Array hex_array(const std::string& text) {
  const std::vector<std::uint8_t> bytes = hex(text);
  Array out{};
  REQUIRE(bytes.size() == out.size());
  std::copy(bytes.begin(), bytes.end(), out.begin());
  return out;
}

const AesKey kRfcKey = {0x2b, 0x7e, 0x15, 0x16, 0x28, 0xae, 0xd2, 0xa6, 0xab, 0xf7, 0x15, 0x88, 0x09, 0xcf, 0x4f, 0x3c};
const std::string kRfcMessage =
    "6bc1bee2 2e409f96 e93d7e11 7393172a ae2d8a57 1e03ac9c 9eb76fac 45af8e51 "
    "30c81c46 a35ce411 e5fbc119 1a0a52ef f69f2445 df4f9b17 ad2b417b e66c3710";

CmacTag oracle(const AesKey& key, const std::vector<std::uint8_t>& message) {
  CmacTag tag{};
  const mbedtls_cipher_info_t* info = mbedtls_cipher_info_from_type(MBEDTLS_CIPHER_AES_128_ECB);
  const std::uint8_t none = 0;  // Mbed TLS refuses a null pointer even for an empty message
  const std::uint8_t* input = message.empty() ? &none : message.data();
  REQUIRE(mbedtls_cipher_cmac(info, key.data(), 128, input, message.size(), tag.data()) == 0);
  return tag;
}

}  // namespace

TEST_CASE("cmac_matches_the_four_examples_of_rfc_4493", "[cmac]") {
  const std::vector<std::uint8_t> m = hex(kRfcMessage);
  struct Example {
    std::size_t length;
    const char* tag;
  };
  const Example examples[] = {
      {0, "bb1d6929 e9593728 7fa37d12 9b756746"},
      {16, "070a16b4 6b4d4144 f79bdd9d d04a287c"},
      {40, "dfa66747 de9ae630 30ca3261 1497c827"},
      {64, "51f0bebf 7e3b9d92 fc497417 79363cfe"},
  };
  Aes128Cmac cmac(kRfcKey);
  for (const Example& e : examples) {
    INFO("message length " << e.length);
    CHECK(cmac.compute(m.data(), e.length) == hex_array<CmacTag>(e.tag));
  }
}

TEST_CASE("cmac_is_the_same_whichever_way_the_message_is_split_into_updates", "[cmac]") {
  const std::vector<std::uint8_t> m = hex(kRfcMessage);
  Aes128Cmac cmac(kRfcKey);
  const CmacTag whole = cmac.compute(m.data(), 40);
  for (std::size_t first = 0; first <= 40; ++first) {
    cmac.start();
    cmac.update(m.data(), first);
    cmac.update(m.data() + first, 40 - first);
    CHECK(cmac.finish() == whole);
  }
}

TEST_CASE("cmac_agrees_with_mbedtls_cipher_cmac_on_random_keys_and_messages", "[cmac]") {
  std::mt19937 rng(20261224);
  std::uniform_int_distribution<int> byte(0, 255);
  std::uniform_int_distribution<std::size_t> length(0, 200);
  for (int trial = 0; trial < 300; ++trial) {
    AesKey key{};
    for (auto& b : key) b = static_cast<std::uint8_t>(byte(rng));
    std::vector<std::uint8_t> message(length(rng));
    for (auto& b : message) b = static_cast<std::uint8_t>(byte(rng));
    Aes128Cmac cmac(key);
    cmac.start();
    std::size_t done = 0;
    while (done < message.size()) {  // random chunks, empty ones among them
      const std::size_t chunk = std::min(message.size() - done, length(rng) % 37);
      cmac.update(message.data() + done, chunk);
      done += chunk;
    }
    INFO("trial " << trial << ", length " << message.size());
    REQUIRE(cmac.finish() == oracle(key, message));
  }
}

TEST_CASE("a_copied_cmac_computes_with_its_own_key_schedule", "[cmac]") {
  const std::vector<std::uint8_t> m = hex(kRfcMessage);
  auto original = std::make_unique<Aes128Cmac>(kRfcKey);
  const Aes128Cmac copy(*original);
  Aes128Cmac assigned(AesKey{});
  assigned = *original;
  original.reset();  // the copies must not point into the destroyed object's round keys
  Aes128Cmac copy_again(copy);
  CHECK(copy_again.compute(m.data(), 64) == hex_array<CmacTag>("51f0bebf 7e3b9d92 fc497417 79363cfe"));
  CHECK(assigned.compute(m.data(), 16) == hex_array<CmacTag>("070a16b4 6b4d4144 f79bdd9d d04a287c"));
}

TEST_CASE("a_different_key_or_a_flipped_bit_changes_the_tag", "[cmac]") {
  std::vector<std::uint8_t> m = hex(kRfcMessage);
  Aes128Cmac cmac(kRfcKey);
  const CmacTag tag = cmac.compute(m.data(), m.size());
  AesKey other = kRfcKey;
  other[15] = static_cast<std::uint8_t>(other[15] ^ 1U);
  CHECK(Aes128Cmac(other).compute(m.data(), m.size()) != tag);
  for (std::size_t bit = 0; bit < m.size() * 8; bit += 7) {
    m[bit / 8] = static_cast<std::uint8_t>(m[bit / 8] ^ (1U << (bit % 8)));
    CHECK(cmac.compute(m.data(), m.size()) != tag);
    m[bit / 8] = static_cast<std::uint8_t>(m[bit / 8] ^ (1U << (bit % 8)));
  }
}
