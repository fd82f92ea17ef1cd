// The YAML-subset parser: the structures the project's files use, and every malformed or hostile
// input refused with its line instead of a crash or a silent misreading.
#include <string>

#include <catch2/catch.hpp>

#include "vservo/hal/yaml_document.hpp"

using vservo::hal::kMaxYamlBytes;
using vservo::hal::kMaxYamlDepth;
using vservo::hal::parse_yaml;
using vservo::hal::read_yaml_file;
using vservo::hal::YamlError;
using vservo::hal::YamlNode;

namespace {

YamlNode parse(const std::string& text) { return parse_yaml(text, "test.yaml"); }

// The error's line and message for text that must be refused.
void check_refused(const std::string& text, int line, const std::string& words) {
  try {
    parse(text);
    FAIL("accepted: " << text);
  } catch (const YamlError& e) {
    INFO(e.what());
    CHECK(e.line() == line);
    CHECK(e.source() == "test.yaml");
    CHECK_THAT(e.what(), Catch::Contains("test.yaml:" + std::to_string(line) + ":") && Catch::Contains(words));
  }
}

const YamlNode& at(const YamlNode& map, const std::string& key) {
  const YamlNode* n = map.find(key);
  REQUIRE(n != nullptr);
  return *n;
}

}  // namespace

TEST_CASE("yaml_reads_directive_document_start_comments_and_block_mappings") {
  const YamlNode root = parse(
      "%YAML:1.0\n---\n# a comment\nname: viper850   # trailing comment\n\nouter:\n  inner: 1\n"
      "  deeper:\n    x: -2.5e-3\n  after: two words\nlast: end\n");
  REQUIRE(root.is_mapping());
  CHECK(root.keys() == std::vector<std::string>{"name", "outer", "last"});
  CHECK(at(root, "name").text() == "viper850");
  CHECK(at(root, "name").line() == 4);
  const YamlNode& outer = at(root, "outer");
  REQUIRE(outer.is_mapping());
  CHECK(at(outer, "inner").text() == "1");
  CHECK(at(at(outer, "deeper"), "x").text() == "-2.5e-3");
  CHECK(at(outer, "after").text() == "two words");
  CHECK(at(root, "last").text() == "end");
  CHECK(root.key_line("outer") == 6);
}

TEST_CASE("yaml_reads_quoted_scalars_with_escapes") {
  const YamlNode root = parse(
      "a: 'it''s # not a comment'\nb: \"tab\\t, quote \\\", backslash \\\\: ok\"\nc: \"3\"\n'quoted key': 1\n");
  CHECK(at(root, "a").text() == "it's # not a comment");
  CHECK(at(root, "a").quoted());
  CHECK(at(root, "b").text() == "tab\t, quote \", backslash \\: ok");
  CHECK(at(root, "c").quoted());
  CHECK_FALSE(at(root, "quoted key").quoted());
}

TEST_CASE("yaml_reads_flow_sequences_and_mappings_nested_and_over_lines") {
  const YamlNode root = parse(
      "camera: { px: 600, py: 600.5, name: \"a, b\" }\npose: [0.0, -0.05, 0.5e0, 1, 2, 3]\n"
      "nested: [[1, 2], {a: [3]}, 'x']\nempty: []\nnone: {}\nlong: [1,\n  2, # a comment\n  3]\nafter: 1\n");
  const YamlNode& camera = at(root, "camera");
  REQUIRE(camera.is_mapping());
  CHECK(camera.keys() == std::vector<std::string>{"px", "py", "name"});
  CHECK(at(camera, "name").text() == "a, b");
  const YamlNode& pose = at(root, "pose");
  REQUIRE(pose.is_sequence());
  REQUIRE(pose.size() == 6);
  CHECK(pose.children()[1].text() == "-0.05");
  const YamlNode& nested = at(root, "nested");
  REQUIRE(nested.size() == 3);
  CHECK(nested.children()[0].size() == 2);
  CHECK(at(nested.children()[1], "a").children()[0].text() == "3");
  CHECK(at(root, "empty").is_sequence());
  CHECK(at(root, "empty").size() == 0);
  CHECK(at(root, "none").is_mapping());
  CHECK(at(root, "long").size() == 3);
  CHECK(at(root, "after").line() == 9);
}

TEST_CASE("yaml_reads_block_sequences_of_scalars_flow_mappings_and_block_mappings") {
  const YamlNode root = parse(
      "joints:\n  - { a: 0.075, d: 0.335 }\n  - { a: 0.365, d: 0.0 }\nplain:\n- 1\n- two\n"
      "maps:\n  - name: a\n    value: 1\n  -\n    name: b\n  - - inner\n    - list\nafter: x\n");
  const YamlNode& joints = at(root, "joints");
  REQUIRE(joints.size() == 2);
  CHECK(at(joints.children()[1], "a").text() == "0.365");
  const YamlNode& plain = at(root, "plain");
  REQUIRE(plain.size() == 2);
  CHECK(plain.children()[1].text() == "two");
  const YamlNode& maps = at(root, "maps");
  REQUIRE(maps.size() == 3);
  CHECK(at(maps.children()[0], "value").text() == "1");
  CHECK(at(maps.children()[1], "name").text() == "b");
  REQUIRE(maps.children()[2].is_sequence());
  CHECK(maps.children()[2].children()[1].text() == "list");
  CHECK(at(root, "after").text() == "x");
}

TEST_CASE("yaml_reads_an_empty_document_as_null_and_a_key_without_value_as_null") {
  CHECK(parse("").is_null());
  CHECK(parse("%YAML:1.0\n---\n# nothing\n").is_null());
  const YamlNode root = parse("a:\nb: 1\n");
  CHECK(at(root, "a").is_null());
}

TEST_CASE("yaml_reads_crlf_line_ends_and_a_byte_order_mark") {
  const YamlNode root = parse("\xEF\xBB\xBF" "a: 1\r\nb: [1,\r\n  2]\r\nc: 'x'\r\n");
  CHECK(root.keys() == std::vector<std::string>{"a", "b", "c"});
  CHECK(at(root, "a").text() == "1");
  CHECK(at(root, "b").size() == 2);
  CHECK(at(root, "c").text() == "x");
}

TEST_CASE("yaml_refuses_tabs") {
  check_refused("a:\n\tb: 1\n", 2, "tab");
  check_refused("a: [1,\t2]\n", 1, "tab");
}

TEST_CASE("yaml_refuses_control_characters_in_content") {
  // A NUL in a value (an arm parameter file's path, say) would cut it short wherever it is used as
  // a C string, and begin the error message naming it with an end of string (the fuzzer's finding).
  check_refused(std::string("a: 1\narm_parameters: \0\0viper850\n", 32), 2, "control character");
  check_refused("a: x\x1B[0m\n", 1, "control character");
  check_refused("a: [1,\x7F 2]\n", 1, "control character");
}

TEST_CASE("yaml_refuses_bad_indentation") {
  check_refused("a:\n    b: 1\n  c: 2\n", 3, "bad indentation");
  check_refused("a: 1\n  b: 2\n", 2, "bad indentation");
  check_refused("  a: 1\nb: 2\n", 2, "bad indentation");
  check_refused("list:\n  - 1\n   - 2\n", 3, "bad indentation");
}

TEST_CASE("yaml_refuses_unterminated_brackets_and_quotes") {
  check_refused("a: [1, 2\nb: 3\n", 1, "unterminated '['");
  check_refused("a:\n  - [1, 2\n  - 3\n", 2, "unterminated '['");
  check_refused("a: [1, 2\n", 1, "unterminated '['");
  check_refused("a: { x: 1, y: 2\n", 1, "unterminated '{'");
  check_refused("a: \"open\nb: 1\n", 1, "unterminated quoted string");
  check_refused("a: 'open\n", 1, "unterminated quoted string");
  check_refused("a: [1, 2]]\n", 1, "unexpected text");
  check_refused("a: [1 2, 3}\n", 1, "expected ',' or ']'");
}

TEST_CASE("yaml_refuses_duplicate_keys") {
  check_refused("a: 1\nb: 2\na: 3\n", 3, "duplicate key 'a' (first at line 1)");
  check_refused("m: { x: 1, x: 2 }\n", 1, "duplicate key 'x'");
}

TEST_CASE("yaml_refuses_what_it_does_not_support") {
  check_refused("a: &anchor 1\n", 1, "anchors");
  check_refused("a: *alias\n", 1, "aliases");
  check_refused("a: !!float 1\n", 1, "tags");
  check_refused("a: |\n  text\n", 1, "block scalars");
  check_refused("a: b: c\n", 1, "': ' inside a plain value");
  check_refused("a: 1\n---\nb: 2\n", 2, "second document");
  check_refused("%TAG ! tag:x\n", 1, "unsupported directive");
  check_refused("a: - 1\n", 1, "sequence item on a key's line");
  check_refused("- 1\nb: 2\n", 2, "expected a sequence item");
  check_refused("a: 1\n- 2\n", 2, "a sequence item where a mapping key was expected");
}

TEST_CASE("yaml_refuses_nesting_deeper_than_the_limit") {
  // Flow: 10000 brackets would overflow a recursive parser without a limit (as OpenCV's does).
  check_refused("a: " + std::string(10000, '[') + std::string(10000, ']') + "\n", 1, "nesting deeper than 32");
  // Block: one mapping per line, 40 levels.
  std::string text;
  for (int k = 0; k < 40; ++k) text += std::string(static_cast<std::size_t>(k), ' ') + "k" + std::to_string(k) + ":\n";
  text += std::string(40, ' ') + "leaf: 1\n";
  check_refused(text, kMaxYamlDepth + 1, "nesting deeper than 32");
  // Exactly the limit is read.
  const std::string deepest = "a: " + std::string(kMaxYamlDepth - 1, '[') + std::string(kMaxYamlDepth - 1, ']') + "\n";
  CHECK_NOTHROW(parse(deepest));
}

TEST_CASE("yaml_refuses_a_file_larger_than_the_limit") {
  const std::string text = "a: " + std::string(kMaxYamlBytes, 'x') + "\n";
  REQUIRE_THROWS_WITH(parse(text), Catch::Contains("test.yaml") && Catch::Contains("larger than"));
}

TEST_CASE("yaml_file_that_cannot_be_opened_is_named") {
  REQUIRE_THROWS_WITH(read_yaml_file("/nonexistent/config.yaml"),
                      Catch::Contains("/nonexistent/config.yaml") && Catch::Contains("cannot open"));
}
