// The bus key file (hal/posix key_file.hpp): 32 hex digits with comments and blanks, and every way a
// key file can be wrong refused naming the file and what is wrong — never a key silently made up.
#include "vservo/hal/key_file.hpp"

#include <sys/stat.h>

#include <catch2/catch.hpp>
#include <cstdio>
#include <fstream>
#include <string>

#include "vservo/hal/seeded_random_source.hpp"
#include "vservo/hal/system_random_source.hpp"

using namespace vservo;

namespace {

std::string write_key(const std::string& name, const std::string& text, mode_t mode = 0600) {
  const std::string path = std::string(VSERVO_TEST_TMP) + "/" + name;
  std::ofstream(path) << text;
  ::chmod(path.c_str(), mode);
  return path;
}

std::string refusal(const std::string& path) {
  try {
    hal::read_key_file(path);
  } catch (const hal::KeyFileError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("a_key_file_gives_its_16_bytes_with_comments_spaces_and_either_case") {
  const std::string path = write_key("good.key", "# bus key of cell 3\n\n  00112233 44556677\n8899AABB ccddeeff\n");
  const protocol::AesKey key = hal::read_key_file(path);
  for (std::size_t k = 0; k < key.size(); ++k) CHECK(key[k] == static_cast<std::uint8_t>(0x11U * k));
}

TEST_CASE("the_repository_test_key_reads") {
  const protocol::AesKey key = hal::read_key_file(VSERVO_TEST_KEY);
  CHECK(key[0] == 0x5f);
  CHECK(key[15] == 0xe4);
}

TEST_CASE("a_bad_key_file_is_refused_naming_the_file_and_the_fault") {
  struct Case {
    const char* name;
    std::string text;
    mode_t mode;
    const char* why;
  };
  const Case cases[] = {
      {"short.key", "0011223344556677\n", 0600, "expected 32 hex digits (a 128-bit AES key), found 16"},
      {"long.key", "00112233445566778899aabbccddeeff00\n", 0600, "found 34"},
      {"letter.key", "0011223344556677889gaabbccddeeff\n", 0600, "line 1: 'g' is not a hex digit"},
      {"zero.key", "00000000000000000000000000000000\n", 0600, "all-zero key"},
      {"writable.key", "00112233445566778899aabbccddeeff\n", 0666, "others may write it"},
      {"empty.key", "", 0600, "found 0"},
  };
  for (const Case& c : cases) {
    const std::string path = write_key(c.name, c.text, c.mode);
    const std::string message = refusal(path);
    INFO(message);
    CHECK(message.find(path + ": ") == 0);
    CHECK(message.find(c.why) != std::string::npos);
  }
  CHECK(refusal(std::string(VSERVO_TEST_TMP) + "/missing.key").find("cannot read") != std::string::npos);
  CHECK(refusal(VSERVO_TEST_TMP).find("not a regular file") != std::string::npos);
}

TEST_CASE("a_seeded_random_source_repeats_its_sequence_and_the_system_one_does_not") {
  hal::SeededRandomSource a(42), b(42), c(43);
  bool all_same = true;
  bool c_differs = false;
  for (int k = 0; k < 8; ++k) {
    const std::uint32_t x = a.random_u32();
    all_same = all_same && x == b.random_u32();
    c_differs = c_differs || x != c.random_u32();
  }
  CHECK(all_same);
  CHECK(c_differs);
  hal::SystemRandomSource system;
  const std::uint32_t first = system.random_u32();
  bool changed = false;
  for (int k = 0; k < 4 && !changed; ++k) changed = system.random_u32() != first;  // 2^-128 to fail
  CHECK(changed);
}
