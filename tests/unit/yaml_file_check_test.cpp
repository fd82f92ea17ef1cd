// check_yaml_file: what cv::FileStorage is never given — files nested deeper than it can parse
// without overflowing its stack, directories, devices, oversized files — and what it is (settings
// files as the project writes them, brackets in quotes and comments).
#include <catch2/catch.hpp>

#include <csignal>
#include <cstdlib>
#include <fstream>
#include <string>

#include "vservo/host/yaml_file_check.hpp"

using namespace vservo;

namespace {

std::string written(const std::string& name, const std::string& text) {
  std::string path = std::string(VSERVO_TEST_TMP) + "/" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

std::string nested(int depth) {
  return std::string(static_cast<std::size_t>(depth), '[') + std::string(static_cast<std::size_t>(depth), ']');
}

// A fuzzers' reproducer of an OpenCV hang (tests/fuzz/regressions/scenario/, read whole) is
// refused, the error naming the file, the line and the rule: "NAME:LINE: MESSAGE".
void check_reproducer_refused(const std::string& name, const std::string& line_and_message) {
  const YamlFileCheck hang = check_yaml_file(std::string(VSERVO_FUZZ_REGRESSION_DIR) + "/scenario/" + name);
  INFO(hang.error);
  CHECK_FALSE(hang.ok);
  CHECK(hang.error.find(name + ":" + line_and_message) != std::string::npos);
}

}  // namespace

TEST_CASE("yaml_check_accepts_settings_files_and_brackets_that_are_not_nesting", "[yaml_check]") {
  const std::string ok = written("ok.yaml",
                                 "%YAML:1.0\n---\nname: a [not] {nested} name\ncamera: { px: 600, size: [640, 480] }\n"
                                 "title: \"" +
                                     std::string(200, '[') + "\"\nother: '" + std::string(200, '{') + "'\n# " +
                                     std::string(200, '[') + "\ndeep: " + nested(kMaxYamlFlowDepth) + "\n");
  const YamlFileCheck check = check_yaml_file(ok);
  INFO(check.error);
  CHECK(check.ok);
}

TEST_CASE("yaml_check_refuses_flow_nesting_beyond_the_limit_naming_the_line", "[yaml_check]") {
  // Two hundred thousand levels crash cv::FileStorage (a stack overflow in OpenCV 4.6); the limit
  // is far below that and far above any settings file.
  for (const int depth : {kMaxYamlFlowDepth + 1, 200000}) {
    const YamlFileCheck check =
        check_yaml_file(written("deep.yaml", "%YAML:1.0\n---\nname: x\nbad: " + nested(depth) + "\n"));
    CHECK_FALSE(check.ok);
    CHECK(check.error.find("deep.yaml:4: collections nested deeper than 64 levels") != std::string::npos);
  }
}

TEST_CASE("yaml_check_refuses_integers_that_the_reader_would_wrap_and_keeps_the_others", "[yaml_check]") {
  // cv::FileStorage reads 4294967326 as 30: every integer literal must fit an int.
  const std::string fine =
      "%YAML:1.0\n---\na: 2147483647\nb: -2147483648\nc: [1, -2, +3]\nd: 4294967326.5\n"
      "e: 1e12\nf: 2026-12-23\ng: \"4294967326\"\nh: v4294967326\n# 4294967326\n";
  const YamlFileCheck ok = check_yaml_file(written("ints.yaml", fine));
  INFO(ok.error);
  CHECK(ok.ok);
  for (const char* value : {"2147483648", "4294967326", "-2147483649", "+2147483648", "99999999999999999999999"}) {
    const YamlFileCheck check =
        check_yaml_file(written("wrap.yaml", "%YAML:1.0\n---\nrun:\n  max_iterations: " + std::string(value) + "\n"));
    INFO(value);
    CHECK_FALSE(check.ok);
    CHECK(check.error.find("wrap.yaml:4: an integer beyond 32 bits") != std::string::npos);
    CHECK(check.error.find("max_iterations") != std::string::npos);
  }
  CHECK_FALSE(check_yaml_file(written("wrap.yaml", "%YAML:1.0\n---\nsize: [640, 4294967776]\n")).ok);
}

TEST_CASE("yaml_check_refuses_a_document_that_starts_indented_naming_the_line", "[yaml_check]") {
  // cv::FileStorage loops forever on these (OpenCV 4.6): vs-sim would hang where it should refuse
  // the file.
  for (const char* hang :
       {"%YAML:1.\n -}\n!  -\n", "%YAML:1.0\n---\n -x\na\n-\n", "%YAML:1.0\n# comment\n\n -x\na\n- 1\n"}) {
    INFO(hang);
    const YamlFileCheck check = check_yaml_file(written("indented.yaml", hang));
    CHECK_FALSE(check.ok);
    CHECK(check.error.find("the document starts indented") != std::string::npos);
  }
  CHECK(check_yaml_file(written("indented.yaml", "%YAML:1.0\n---\n# comment\n  \nkey:\n  - 1\n  -x\n")).ok);
  CHECK(check_yaml_file(written("indented.yaml", "%YAML:1.0\n---\n -x\n")).error.find("indented.yaml:3:") !=
        std::string::npos);
}

TEST_CASE("yaml_check_refuses_a_document_that_starts_with_a_tag_and_keeps_tagged_values", "[yaml_check]") {
  // cv::FileStorage loops forever on the fuzzers' reproducer (OpenCV 4.6): the tag, then what is
  // left of its line, an indented start in effect.
  check_reproducer_refused("opencv_hang_document_starting_with_a_tag.yaml", "3: the document starts with a tag");
  CHECK(check_yaml_file(written("tag.yaml", "%YAML:1.0\n# c\n!x\na: 1\n")).error.find("tag.yaml:3:") !=
        std::string::npos);
  CHECK(check_yaml_file(written("tag.yaml",
                                "%YAML:1.0\n---\nK: !!opencv-matrix\n  rows: 1\n  cols: 1\n  dt: d\n  data: [1.]\n"))
            .ok);
}

TEST_CASE("yaml_check_refuses_control_characters_naming_the_line_and_keeps_tabs_and_crlf", "[yaml_check]") {
  // cv::FileStorage loops forever on a file with NUL bytes after "%" lines (OpenCV 4.6: the
  // fuzzers' reproducer, read whole here); a settings file is text.
  check_reproducer_refused("opencv_hang_after_directives.yaml", "3: a control character (0x00)");
  for (const char control : {'\x01', '\x1B', '\x7F', '\f', '\v'}) {
    const YamlFileCheck check =
        check_yaml_file(written("control.yaml", std::string("%YAML:1.0\n---\na: 1\nb: x") + control + "\n"));
    INFO(static_cast<int>(control));
    CHECK_FALSE(check.ok);
    CHECK(check.error.find("control.yaml:4: a control character") != std::string::npos);
  }
  CHECK(check_yaml_file(written("control.yaml",
                                "%YAML:1.0\r\n---\r\na:\t1\r\nname: \"\xC2\xA7"
                                "2.3\"\r\n"))
            .ok);
  CHECK_FALSE(check_yaml_file(written("control.yaml", std::string("%YAML:1.0\n---\na: 1\0\n", 20))).ok);
}

TEST_CASE("yaml_check_refuses_more_than_one_document_naming_the_line", "[yaml_check]") {
  // cv::FileStorage loops forever on the first (OpenCV 4.6; the long fuzz run's reproducer is read
  // whole too); a settings file is one document, its directives before it.
  check_reproducer_refused("opencv_hang_directive_after_document_start.yaml", "2: content after the document start");
  const struct {
    const char* text;
    const char* error;
  } refused[] = {
      {"%YAML:1.0\n--- %YAML:1.0\n--P-\n", "doc.yaml:2: content after the document start"},
      {"%YAML:1.0\n---\na: 1\n---\nb: 2\n", "doc.yaml:4: a second document"},
      {"%YAML:1.0\n---\n%YAML:1.0\na: 1\n", "doc.yaml:3: a directive (%) after the document started"},
      {"%YAML:1.0\na: 1\n%TAG ! x\n", "doc.yaml:3: a directive (%) after the document started"},
      {"%YAML:1.0\n---\na: 1\n...\n", "doc.yaml:4: an end of document"},
  };
  for (const auto& r : refused) {
    INFO(r.text);
    const YamlFileCheck check = check_yaml_file(written("doc.yaml", r.text));
    CHECK_FALSE(check.ok);
    CHECK(check.error.find(r.error) != std::string::npos);
  }
  for (const char* fine : {"%YAML:1.0\n---\na: 1\n", "%YAML:1.0\n# a comment\n--- # start\na: 1\n", "a: 1\nb: ---\n",
                           "%YAML:1.0\na: \"--- %\"\n", "%YAML:1.0\n---   \r\na: 1\r\n"}) {
    INFO(fine);
    CHECK(check_yaml_file(written("doc.yaml", fine)).ok);
  }
}

TEST_CASE("yaml_check_bounds_the_parse_in_a_child_that_must_finish_in_time", "[yaml_check]") {
  // The bound behind the rules: a parser that loops or crashes on a text the rules let through
  // refuses the file, and the caller goes on.
  // Unsigned: a signed counter overflows within the second on a fast core, and under UBSan the
  // child then exits instead of looping.
  const auto loops = [](const std::string&) {
    for (volatile unsigned spin = 0;; spin = spin + 1U) {
    }
  };
  const auto crashes = [](const std::string&) {
    std::signal(SIGABRT, SIG_DFL);  // the child dies of it (Catch2 would catch it)
    std::abort();
  };
  const auto returns = [](const std::string&) {};
  CHECK(bounded_parse_problem("a: 1\n", loops, 1) == "the YAML parser did not finish within 1 s");
  CHECK(bounded_parse_problem("a: 1\n", crashes, 1).find("the YAML parser crashed on it (signal") == 0);
  CHECK(bounded_parse_problem("a: 1\n", returns, 1).empty());
}

TEST_CASE("yaml_check_refuses_what_is_not_a_regular_file_of_settings_size", "[yaml_check]") {
  CHECK(check_yaml_file("no/such/file.yaml").error.find("no such file") != std::string::npos);
  CHECK(check_yaml_file(VSERVO_TEST_TMP).error.find("not a regular file") != std::string::npos);
  CHECK(check_yaml_file("/dev/zero").error.find("not a regular file") != std::string::npos);
  const YamlFileCheck big = check_yaml_file(written("big.yaml", std::string(kMaxYamlFileBytes + 1, ' ')));
  CHECK(big.error.find("more than a settings file's") != std::string::npos);
}
