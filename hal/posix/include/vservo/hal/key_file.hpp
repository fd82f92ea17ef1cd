// The installation's bus key on a PC (docs/protocol.md, "Authentication"): a text file holding the
// 128-bit AES key as 32 hexadecimal digits, '#' comment lines and blank lines allowed — one per
// installation, made with `od -An -tx1 -N16 /dev/urandom | tr -d ' \n' > bus.key`, kept outside
// the repository with mode 600. The repository's tests/data/keys/test.key is for tests only.
#pragma once

#include <stdexcept>
#include <string>

#include "vservo/protocol/aes128_cmac.hpp"

namespace vservo::hal {

// What is wrong with a key file, its path first.
class KeyFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Reads a key file; throws KeyFileError for a missing or unreadable file, anything but 32 hex
// digits, the all-zero key (no key), or a file others may write (anyone could replace the key).
protocol::AesKey read_key_file(const std::string& path);

}  // namespace vservo::hal
