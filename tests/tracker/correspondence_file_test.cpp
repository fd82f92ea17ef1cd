// Correspondence files: "X Y Z u v" a line, with the line of every malformed one.
#include <catch2/catch.hpp>

#include "vservo/tracker/correspondence_file.hpp"

using namespace vservo::tracker;

namespace {

void expect_error(const std::string& text, const std::string& message) {
  const CorrespondenceFileResult r = parse_correspondences(text);
  INFO(text);
  CHECK_FALSE(r.ok());
  CHECK(r.correspondences.empty());
  CHECK_THAT(r.error, Catch::Matchers::Contains(message));
}

}  // namespace

TEST_CASE("parse_correspondences_reads_points_and_skips_comments", "[unit][tracker][pose]") {
  const CorrespondenceFileResult r = parse_correspondences(
      "# X Y Z (m)   u v (px)\n\n-0.1 -0.1 -0.1  250.5 180.25  # corner 0\r\n0.1 -0.1 -0.1\t390 181\n   # done\n");
  INFO(r.error);
  REQUIRE(r.ok());
  REQUIRE(r.correspondences.size() == 2);
  CHECK(r.correspondences[0].object == Eigen::Vector3d(-0.1, -0.1, -0.1));
  CHECK(r.correspondences[0].pixel == Eigen::Vector2d(250.5, 180.25));
  CHECK(r.correspondences[1].pixel == Eigen::Vector2d(390, 181));
}

TEST_CASE("parse_correspondences_rejects_malformed_lines", "[unit][tracker][pose]") {
  expect_error("", "no correspondences");
  expect_error("# only comments\n\n", "no correspondences");
  expect_error("0 0 0 1 2\n0 0 0 1\n", "line 2: expected 5 numbers 'X Y Z u v', got 4");
  expect_error("0 0 0 1 2 3\n", "line 1: unexpected '3' after 'X Y Z u v'");
  expect_error("\n\n0 0 z 1 2\n", "line 3: expected a number, got 'z'");
  expect_error("0 0 0 inf 2\n", "line 1: the number 'inf' is not finite");
}

TEST_CASE("load_correspondence_file_names_the_file", "[unit][tracker][pose]") {
  CHECK_THAT(load_correspondence_file("/nonexistent/points.txt").error,
             Catch::Matchers::Contains("/nonexistent/points.txt: cannot read correspondence file"));
}
