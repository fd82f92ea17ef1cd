// The bus key of the tests, the same as tests/data/keys/test.key (the process tests' file).
#pragma once

#include "vservo/app/controller_config.hpp"
#include "vservo/protocol/aes128_cmac.hpp"

namespace vservo::test {

inline constexpr protocol::AesKey kTestKey = {0x5f, 0x3a, 0x9c, 0x0e, 0x71, 0xb2, 0xd4, 0x8f,
                                              0xa6, 0xe0, 0x1c, 0x93, 0x2d, 0x7b, 0x58, 0xe4};

// A controller configuration with the tests' key (a configuration without a key is invalid).
template <typename S>
app::ControllerConfig<S> with_test_key(app::ControllerConfig<S> config = {}) {
  config.key = kTestKey;
  return config;
}

}  // namespace vservo::test
