// The YAML-subset reader on the project's own files: every scenario in scenarios/ and the arm's
// parameter file give the same tree and values as OpenCV's FileStorage, which read them before.
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <catch2/catch.hpp>
#include <opencv2/core/persistence.hpp>

#include "vservo/hal/yaml_document.hpp"
#include "vservo/hal/yaml_field_reader.hpp"

using vservo::hal::parse_yaml_number;
using vservo::hal::read_yaml_file;
using vservo::hal::YamlNode;

namespace {

void check_same(const cv::FileNode& cv_node, const YamlNode& node, const std::string& path) {
  INFO(path << " (line " << node.line() << ")");
  if (cv_node.isMap()) {
    REQUIRE(node.is_mapping());
    std::vector<std::string> keys = cv_node.keys();
    REQUIRE(keys == node.keys());
    for (const std::string& key : keys) check_same(cv_node[key], *node.find(key), path + "." + key);
  } else if (cv_node.isSeq()) {
    REQUIRE(node.is_sequence());
    REQUIRE(cv_node.size() == node.size());
    for (std::size_t i = 0; i < node.size(); ++i) {
      check_same(cv_node[static_cast<int>(i)], node.children()[i], path + "[" + std::to_string(i) + "]");
    }
  } else if (cv_node.isInt() || cv_node.isReal()) {
    REQUIRE(node.is_scalar());
    REQUIRE_FALSE(node.quoted());
    double v = 0.0;
    REQUIRE(parse_yaml_number(node.text(), v));
    // OpenCV's own decimal conversion may differ from a correctly rounded one by an ulp or so.
    CHECK(v == Approx(cv_node.real()).epsilon(1e-15).margin(1e-300));
  } else {
    REQUIRE(cv_node.isString());
    REQUIRE(node.is_scalar());
    CHECK(node.text() == cv_node.string());
  }
}

void check_file(const std::string& path) {
  cv::FileStorage file(path, cv::FileStorage::READ);
  REQUIRE(file.isOpened());
  check_same(file.root(), read_yaml_file(path), path);
}

}  // namespace

TEST_CASE("yaml_reader_reads_every_scenario_and_the_arm_file_as_opencv_did") {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(VSERVO_SCENARIO_DIR)) {
    if (entry.path().extension() == ".yaml") files.push_back(entry.path().string());
  }
  REQUIRE(files.size() >= 4);
  files.push_back(VSERVO_VIPER850_YAML);
  files.push_back(VSERVO_SITL_YAML);
  for (const std::string& f : files) check_file(f);
}
