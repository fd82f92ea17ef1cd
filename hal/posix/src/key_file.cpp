#include "vservo/hal/key_file.hpp"

#include <sys/stat.h>

#include <cctype>
#include <fstream>
#include <sstream>

namespace vservo::hal {

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& why) { throw KeyFileError(path + ": " + why); }

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  const char lower = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (lower >= 'a' && lower <= 'f') return lower - 'a' + 10;
  return -1;
}

// The hex digits of the file, comment lines and whitespace dropped.
std::string key_digits(const std::string& path, std::istream& in) {
  std::string digits;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.size() > 256) fail(path, "line " + std::to_string(number) + " is over 256 characters: not a key file");
    const std::size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    for (char c : line.substr(first)) {
      if (c == ' ' || c == '\t' || c == '\r') continue;
      if (hex_value(c) < 0)
        fail(path, "line " + std::to_string(number) + ": '" + std::string(1, c) + "' is not a hex digit");
      digits += c;
    }
  }
  return digits;
}

}  // namespace

protocol::AesKey read_key_file(const std::string& path) {
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) fail(path, "cannot read the key file (missing?)");
  if (!S_ISREG(info.st_mode)) fail(path, "not a regular file");
  if ((static_cast<unsigned>(info.st_mode) & static_cast<unsigned>(S_IWOTH)) != 0U)
    fail(path, "others may write it: anyone could replace the key (chmod 600)");
  if (info.st_size > 4096) fail(path, "over 4 KiB: not a key file");
  std::ifstream in(path);
  if (!in) fail(path, "cannot read the key file");
  const std::string digits = key_digits(path, in);
  if (digits.size() != 32) {
    fail(path, "expected 32 hex digits (a 128-bit AES key), found " + std::to_string(digits.size()));
  }
  protocol::AesKey key{};
  bool zero = true;
  for (std::size_t k = 0; k < key.size(); ++k) {
    key[k] = static_cast<std::uint8_t>(hex_value(digits[2 * k]) * 16 + hex_value(digits[2 * k + 1]));
    zero = zero && key[k] == 0;
  }
  if (zero) fail(path, "the all-zero key is no key");
  return key;
}

}  // namespace vservo::hal
