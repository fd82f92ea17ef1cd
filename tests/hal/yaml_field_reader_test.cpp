// The field-checked reader over a YAML-subset document: values converted and range-checked, every
// error naming the file, the line and the field by its full path, unknown keys refused.
#include <cmath>
#include <limits>
#include <string>

#include <catch2/catch.hpp>

#include "vservo/hal/yaml_document.hpp"
#include "vservo/hal/yaml_field_reader.hpp"

using vservo::hal::parse_yaml;
using vservo::hal::parse_yaml_number;
using vservo::hal::YamlError;
using vservo::hal::YamlFieldReader;
using vservo::hal::YamlNode;

namespace {

constexpr double kBig = std::numeric_limits<double>::max();

// Runs `read` on the root reader of `text` and checks the error it must throw.
template <typename Read>
void check_error(const std::string& text, Read read, int line, const std::string& field, const std::string& words) {
  const YamlNode root = parse_yaml(text, "cfg.yaml");
  YamlFieldReader r(&root, "", "cfg.yaml");
  try {
    read(r);
    r.finish();
    FAIL("accepted: " << text);
  } catch (const YamlError& e) {
    INFO(e.what());
    CHECK(e.line() == line);
    CHECK(e.field() == field);
    CHECK_THAT(e.what(), Catch::StartsWith("cfg.yaml:" + std::to_string(line) + ": " + field + ": ") &&
                             Catch::Contains(words));
  }
}

}  // namespace

TEST_CASE("yaml_number_parses_yaml_decimals_and_special_values") {
  double v = 0.0;
  CHECK((parse_yaml_number("3.0e-4", v) && v == 3.0e-4));
  CHECK((parse_yaml_number("-20", v) && v == -20.0));
  CHECK((parse_yaml_number("+.5", v) && v == 0.5));
  CHECK((parse_yaml_number("40.10704565915762", v) && v == 40.10704565915762));
  CHECK((parse_yaml_number(".inf", v) && std::isinf(v) && v > 0));
  CHECK((parse_yaml_number("-.Inf", v) && std::isinf(v) && v < 0));
  CHECK((parse_yaml_number(".nan", v) && std::isnan(v)));
  CHECK((parse_yaml_number("1e999", v) && std::isinf(v)));
  for (const char* bad : {"", "fast", "1.2.3", "1e", "0x10", "inf", "nan", "1,5", "--1", ".", "1 2"}) {
    INFO(bad);
    CHECK_FALSE(parse_yaml_number(bad, v));
  }
}

TEST_CASE("yaml_reader_reads_fields_with_defaults") {
  const YamlNode root = parse_yaml(
      "period_ms: 20\ngain: 0.5\nname: 'x'\nflag: true\narm: bus_only\nhome: [0, -90, 180, 0, 60, 0]\n"
      "nested: { a: 1 }\nlist: [{ b: 2 }, { b: 3 }]\n",
      "cfg.yaml");
  YamlFieldReader r(&root, "", "cfg.yaml");
  CHECK(r.integer("period_ms", 10, 1, 1000) == 20);
  CHECK(r.integer("missing_integer", 10, 1, 1000) == 10);
  CHECK(r.number("gain", 1.0, 0.0, 10.0) == 0.5);
  CHECK(r.number("missing_number", 1.5, 0.0, 10.0) == 1.5);
  CHECK(r.required_text("name") == "x");
  CHECK(r.boolean("flag", false));
  CHECK(r.choice("arm", 0, {"simulated", "bus_only"}) == 1);
  CHECK(r.required_numbers<6>("home", -360.0, 360.0)[2] == 180.0);
  YamlFieldReader nested = r.child("nested");
  CHECK(nested.integer("a", 0, 0, 9) == 1);
  nested.finish();
  std::vector<YamlFieldReader> items = r.mappings("list", 1, 4);
  REQUIRE(items.size() == 2);
  CHECK(items[1].integer("b", 0, 0, 9) == 3);
  CHECK_FALSE(r.child("absent").has("anything"));
  CHECK_NOTHROW(r.finish());
}

TEST_CASE("yaml_reader_names_file_line_and_full_path_of_a_bad_value") {
  check_error("arm:\n  ok: 1\n  home_deg: [0, 1, x]\n",
              [](YamlFieldReader& r) { r.child("arm").numbers<3>("home_deg", {}, -1e3, 1e3); }, 3, "arm.home_deg[2]",
              "must be a number, got 'x'");
  check_error("joints:\n  - { a: 1 }\n  - { a: .nan }\n",
              [](YamlFieldReader& r) {
                for (YamlFieldReader& j : r.mappings("joints", 2, 2)) j.required_number("a", -kBig, kBig);
              },
              3, "joints[1].a", "must be finite");
}

TEST_CASE("yaml_reader_refuses_numbers_out_of_range_and_malformed") {
  check_error("gain: 11\n", [](YamlFieldReader& r) { r.number("gain", 1.0, 0.0, 10.0); }, 1, "gain",
              "must be in [0, 10], got 11");
  check_error("gain: .inf\n", [](YamlFieldReader& r) { r.number("gain", 1.0, 0.0, kBig); }, 1, "gain", "must be finite");
  check_error("gain: \"1\"\n", [](YamlFieldReader& r) { r.number("gain", 1.0, 0.0, 10.0); }, 1, "gain",
              "must be a number, got the string \"1\"");
  check_error("gain: [1]\n", [](YamlFieldReader& r) { r.number("gain", 1.0, 0.0, 10.0); }, 1, "gain",
              "got a sequence");
}

TEST_CASE("yaml_reader_refuses_integers_out_of_range_and_non_integers") {
  check_error("period_ms: 0\n", [](YamlFieldReader& r) { r.integer("period_ms", 20, 1, 1000); }, 1, "period_ms",
              "must be an integer in [1, 1000], got 0");
  check_error("period_ms: 99999999999999999999999\n", [](YamlFieldReader& r) { r.integer("period_ms", 20, 1, 1000); },
              1, "period_ms", "must be an integer in [1, 1000]");
  check_error("period_ms: 20.0\n", [](YamlFieldReader& r) { r.integer("period_ms", 20, 1, 1000); }, 1, "period_ms",
              "must be an integer, got '20.0'");
}

TEST_CASE("yaml_reader_refuses_missing_required_fields_and_keys_without_value") {
  check_error("a: 1\n", [](YamlFieldReader& r) { r.required_number("b", 0.0, 9.0); }, 1, "b", "missing");
  check_error("a:\nb: 1\n", [](YamlFieldReader& r) { r.number("a", 0.0, 0.0, 9.0); }, 1, "a", "has no value");
  check_error("home: [1, 2]\n", [](YamlFieldReader& r) { r.numbers<3>("home", {}, 0.0, 9.0); }, 1, "home",
              "has 2 values, wants 3");
}

TEST_CASE("yaml_reader_refuses_bad_choices_and_booleans") {
  check_error("arm: real\n", [](YamlFieldReader& r) { r.choice("arm", 0, {"simulated", "bus_only"}); }, 1, "arm",
              "must be one of simulated, bus_only, got 'real'");
  check_error("flag: yes\n", [](YamlFieldReader& r) { r.boolean("flag", false); }, 1, "flag", "must be true or false");
}

TEST_CASE("yaml_reader_finish_refuses_unknown_keys") {
  check_error("period_ms: 20\nperiod_msec: 10\n", [](YamlFieldReader& r) { r.integer("period_ms", 20, 1, 1000); }, 2,
              "period_msec", "unknown field");
  check_error("arm:\n  home_deg: [0]\n  homedeg: [0]\n",
              [](YamlFieldReader& r) {
                YamlFieldReader arm = r.child("arm");
                arm.number_list("home_deg", 1, 1, -1.0, 1.0);
                arm.finish();
              },
              3, "arm.homedeg", "unknown field");
}

TEST_CASE("yaml_reader_refuses_a_top_level_that_is_no_mapping") {
  const YamlNode root = parse_yaml("- 1\n- 2\n", "cfg.yaml");
  REQUIRE_THROWS_WITH(YamlFieldReader(&root, "", "cfg.yaml"),
                      Catch::StartsWith("cfg.yaml:1: top level: must be a mapping"));
}
