// The .cao V1 loader: every feature kind read back exactly, includes, the writer's round trip, and
// every rejection with the line it points at.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <Eigen/Geometry>

#include "vservo/tracker/cao_model.hpp"

using namespace vservo::tracker;

namespace {

const std::string kModelDir = VSERVO_MODEL_DIR;

std::string temp_path(const std::string& name) {
  const char* dir = std::getenv("TMPDIR");
  return std::string(dir ? dir : "/tmp") + "/vservo_cao_" + name;
}

std::string write_file(const std::string& name, const std::string& text) {
  const std::string path = temp_path(name);
  std::ofstream(path) << text;
  return path;
}

// A triangle given three ways; each line number below is the one the rejection tests replace.
//  1 V1 | 2 points | 3-5 points | 6 lines | 7-9 lines | 10 faces from lines | 11 face
// 12 faces from points | 13 face | 14 cylinders | 15 circles
const std::string kTriangle =
    "V1\n"
    "3\n"
    "0 0 0\n"
    "1 0 0\n"
    "0 1 0\n"
    "3\n"
    "0 1\n"
    "1 2\n"
    "2 0\n"
    "1\n"
    "3 0 1 2\n"
    "1\n"
    "3 0 1 2\n"
    "0\n"
    "0\n";

// kTriangle with its line `number` (1-based) replaced by `text` (which may hold several lines).
std::string with_line(const std::string& base, int number, const std::string& text) {
  std::istringstream in(base);
  std::string out, line;
  for (int n = 1; std::getline(in, line); ++n) out += (n == number ? text : line) + "\n";
  return out;
}

CaoModel load_ok(const CaoLoadResult& result) {
  INFO(describe(result.error));
  REQUIRE(result.model.has_value());
  CHECK(result.error.line == 0);
  CHECK(result.error.message.empty());
  return *result.model;
}

void expect_error(const std::string& text, int line, const std::string& message) {
  const CaoLoadResult result = load_cao(text);
  INFO(text);
  INFO(describe(result.error));
  REQUIRE_FALSE(result.model.has_value());
  CHECK(result.error.line == line);
  CHECK_THAT(result.error.message, Catch::Matchers::Contains(message));
}

}  // namespace

TEST_CASE("load_cao_reads_cube_faces_from_points", "[unit][tracker][cao]") {
  const CaoModel m = load_ok(load_cao_file(kModelDir + "/cube.cao"));
  REQUIRE(m.points.size() == 8);
  CHECK(m.points[0] == Eigen::Vector3d(-0.1, -0.1, -0.1));
  CHECK(m.points[6] == Eigen::Vector3d(0.1, 0.1, 0.1));
  CHECK(m.lines.empty());
  REQUIRE(m.faces.size() == 6);
  CHECK(m.faces[0].points == std::vector<int>{0, 3, 2, 1});
  CHECK(m.faces[0].lines.empty());
  CHECK(m.faces[0].name == "bottom");
  CHECK(m.faces[5].points == std::vector<int>{1, 2, 6, 5});
  CHECK(m.faces[5].name == "right");
  CHECK(m.cylinders.empty());
  CHECK(m.circles.empty());
  // The file's faces are counter-clockwise seen from outside: every normal points away from the
  // centre, which the tracker's visibility test relies on.
  for (const CaoFace& f : m.faces) {
    const Eigen::Vector3d& a = m.points[static_cast<std::size_t>(f.points[0])];
    const Eigen::Vector3d& b = m.points[static_cast<std::size_t>(f.points[1])];
    const Eigen::Vector3d& c = m.points[static_cast<std::size_t>(f.points[2])];
    CHECK((b - a).cross(c - b).dot(a) > 0.0);
  }
}

TEST_CASE("load_cao_reads_every_feature_kind", "[unit][tracker][cao]") {
  const CaoModel m = load_ok(load_cao_file(kModelDir + "/every_feature.cao"));
  REQUIRE(m.points.size() == 7);
  CHECK(m.points[2] == Eigen::Vector3d(0.2, 0.1, 0.0));
  CHECK(m.points[5] == Eigen::Vector3d(0.1, 0.05, 0.3));  // written "+1e-1 5E-2 0.3"
  REQUIRE(m.lines.size() == 5);
  CHECK(m.lines[0].first == 0);
  CHECK(m.lines[0].second == 1);
  CHECK(m.lines[0].name == "front");
  CHECK(m.lines[1].first == 2);
  CHECK(m.lines[1].second == 1);
  CHECK(m.lines[1].name.empty());
  CHECK(m.lines[4].name == "post axis");
  REQUIRE(m.faces.size() == 2);
  CHECK(m.faces[0].points == std::vector<int>{0, 1, 2, 3});
  CHECK(m.faces[0].lines == std::vector<int>{0, 1, 2, 3});
  CHECK(m.faces[0].name == "plate");
  CHECK(m.faces[1].points == std::vector<int>{1, 6, 2});
  CHECK(m.faces[1].lines.empty());
  CHECK(m.faces[1].name == "flap");
  REQUIRE(m.cylinders.size() == 1);
  CHECK(m.cylinders[0].axis_first == 4);
  CHECK(m.cylinders[0].axis_second == 5);
  CHECK(m.cylinders[0].radius == 0.02);
  CHECK(m.cylinders[0].name == "post");
  REQUIRE(m.circles.size() == 1);
  CHECK(m.circles[0].radius == 0.03);
  CHECK(m.circles[0].centre == 4);
  CHECK(m.circles[0].on_plane_first == 0);
  CHECK(m.circles[0].on_plane_second == 1);
  CHECK(m.circles[0].name == "rim");
}

TEST_CASE("load_cao_chains_face_lines_in_either_direction", "[unit][tracker][cao]") {
  // Line 2 written "0 2" instead of "2 0" is walked backwards; the face "0 2 1" walks line 0
  // backwards, as the loop starts with the first line's endpoint not shared with the second line.
  const CaoModel forward = load_ok(load_cao(with_line(kTriangle, 9, "0 2")));
  CHECK(forward.faces[0].points == std::vector<int>{0, 1, 2});
  const CaoModel backward = load_ok(load_cao(with_line(kTriangle, 11, "3 0 2 1")));
  CHECK(backward.faces[0].points == std::vector<int>{1, 0, 2});
  CHECK(backward.faces[0].lines == std::vector<int>{0, 2, 1});
}

TEST_CASE("load_cao_skips_comments_blank_lines_and_carriage_returns", "[unit][tracker][cao]") {
  const std::string text =
      "# leading comment\r\n\r\nV1 # version\r\n  3   # points\r\n0 0 0\r\n# between points\r\n\t1 0 0\r\n0 1 0#tight\r\n"
      "0\r\n0\r\n1\r\n3 0 1 2 name=\"a # b\"   # a quoted '#' is part of the name\r\n";
  const CaoModel m = load_ok(load_cao(text));
  CHECK(m.points.size() == 3);
  CHECK(m.points[1] == Eigen::Vector3d(1, 0, 0));
  REQUIRE(m.faces.size() == 1);
  CHECK(m.faces[0].name == "a # b");
}

TEST_CASE("load_cao_allows_missing_cylinder_and_circle_sections", "[unit][tracker][cao]") {
  // ViSP reads models that end after the faces (older files) or after the cylinders.
  std::string text = kTriangle.substr(0, kTriangle.size() - 4);  // without "0\n0\n"
  CHECK(load_ok(load_cao(text)).faces.size() == 2);
  text += "1\n0 1 0.5\n";
  const CaoModel m = load_ok(load_cao(text));
  REQUIRE(m.cylinders.size() == 1);
  CHECK(m.cylinders[0].radius == 0.5);
  CHECK(m.circles.empty());
}

TEST_CASE("load_cao_ignores_the_level_of_detail_attributes", "[unit][tracker][cao]") {
  const CaoModel m = load_ok(load_cao(with_line(
      kTriangle, 7, "0 1 useLod=1 minLineLengthThreshold=+12.5 minPolygonAreaThreshold=0 name=edge")));
  CHECK(m.lines[0].name == "edge");
  CHECK(load_cao(with_line(kTriangle, 7, "0 1 useLod=True")).model.has_value());  // any case, as ViSP
  CHECK(load_cao(with_line(kTriangle, 7, "0 1 useLod=FALSE")).model.has_value());
}

TEST_CASE("load_cao_file_merges_includes_with_their_transform", "[unit][tracker][cao]") {
  const CaoModel m = load_ok(load_cao_file(kModelDir + "/assembly.cao"));
  // cube (8 points), every_feature (7), then the file's own 2.
  REQUIRE(m.points.size() == 17);
  // cube point 1 (0.1, -0.1, -0.1) turned 90° about z gives (0.1, 0.1, -0.1), then + (1, 0, 0);
  // rotation_exp of π/2 is exact to a few ulps.
  CHECK((m.points[1] - Eigen::Vector3d(1.1, 0.1, -0.1)).norm() < 1e-15);
  CHECK(m.points[8 + 5] == Eigen::Vector3d(0.1, 0.05, 0.3));
  CHECK(m.points[16] == Eigen::Vector3d(0, 0, 1));
  REQUIRE(m.lines.size() == 6);
  CHECK(m.lines[1].first == 8 + 2);  // every_feature's line 1 "2 1", shifted by the cube's points
  CHECK(m.lines[5].first == 15);
  CHECK(m.lines[5].second == 16);
  CHECK(m.lines[5].name == "mast");
  REQUIRE(m.faces.size() == 8);
  CHECK(m.faces[0].points == std::vector<int>{0, 3, 2, 1});
  CHECK(m.faces[6].points == std::vector<int>{8, 9, 10, 11});
  CHECK(m.faces[6].lines == std::vector<int>{0, 1, 2, 3});  // every_feature's lines come first
  CHECK(m.cylinders.at(0).axis_first == 12);
  CHECK(m.circles.at(0).on_plane_second == 9);
}

TEST_CASE("load_cao_rejects_includes_without_a_file", "[unit][tracker][cao]") {
  expect_error("V1\nload(\"cube.cao\")\n" + kTriangle.substr(3), 2, "only supported when loading a file");
}

TEST_CASE("load_cao_rejects_malformed_includes", "[unit][tracker][cao]") {
  const std::string rest = kTriangle.substr(3);
  expect_error("V1\nload(\"cube.cao\"\n" + rest, 2, "expected ')'");
  expect_error("V1\nload(cube.cao)\n" + rest, 2, "expected a quoted path");
  expect_error("V1\nload(\"\")\n" + rest, 2, "empty path");
  expect_error("V1\nload(\"a.cao\", s=[1;2;3])\n" + rest, 2, "unknown load(...) parameter");
  expect_error("V1\nload(\"a.cao\", t=[1;2])\n" + rest, 2, "expected 3 values");
  expect_error("V1\nload(\"a.cao\", t=[1;2;3;4])\n" + rest, 2, "expected 3 values");
  expect_error("V1\nload(\"a.cao\", tu=[1;2;x])\n" + rest, 2, "expected a finite number");
  expect_error("V1\nload(\"a.cao\", t=[1;2;3], t=[1;2;3])\n" + rest, 2, "given twice");
}

TEST_CASE("load_cao_file_reports_errors_inside_includes", "[unit][tracker][cao]") {
  write_file("bad_child.cao", with_line(kTriangle, 4, "1 0"));
  const CaoLoadResult r = load_cao_file(write_file("parent.cao", "V1\n\nload(\"vservo_cao_bad_child.cao\")\n" + kTriangle.substr(3)));
  REQUIRE_FALSE(r.model);
  CHECK(r.error.line == 3);
  CHECK_THAT(r.error.message, Catch::Matchers::Contains("line 4: expected 3 coordinates for point 1, got 2"));
}

TEST_CASE("load_cao_file_rejects_include_cycles", "[unit][tracker][cao]") {
  write_file("cycle_a.cao", "V1\nload(\"vservo_cao_cycle_b.cao\")\n" + kTriangle.substr(3));
  write_file("cycle_b.cao", "V1\nload(\"vservo_cao_cycle_a.cao\")\n" + kTriangle.substr(3));
  const CaoLoadResult r = load_cao_file(temp_path("cycle_a.cao"));
  REQUIRE_FALSE(r.model);
  CHECK(r.error.line == 2);
  CHECK_THAT(r.error.message, Catch::Matchers::Contains("include cycle"));
}

TEST_CASE("load_cao_file_rejects_includes_nested_too_deep", "[unit][tracker][cao]") {
  const int files = kCaoMaxIncludeDepth + 2;
  for (int i = 0; i < files; ++i) {
    const std::string include =
        i + 1 < files ? "load(\"vservo_cao_deep" + std::to_string(i + 1) + ".cao\")\n" : std::string();
    write_file("deep" + std::to_string(i) + ".cao", "V1\n" + include + kTriangle.substr(3));
  }
  const CaoLoadResult r = load_cao_file(temp_path("deep0.cao"));
  REQUIRE_FALSE(r.model);
  CHECK_THAT(r.error.message, Catch::Matchers::Contains("nested deeper than"));
  // One file fewer is within the limit.
  CHECK(load_cao_file(temp_path("deep1.cao")).model.has_value());
}

TEST_CASE("load_cao_file_reports_an_unreadable_file_at_line_0", "[unit][tracker][cao]") {
  const CaoLoadResult r = load_cao_file("/nonexistent/model.cao");
  REQUIRE_FALSE(r.model);
  CHECK(r.error.line == 0);
  CHECK_THAT(r.error.message, Catch::Matchers::Contains("cannot read file"));
  CHECK_FALSE(load_cao_file(kModelDir).model);  // a directory
}

TEST_CASE("to_cao_text_round_trips_every_feature", "[unit][tracker][cao]") {
  for (const char* file : {"cube.cao", "every_feature.cao", "assembly.cao"}) {
    INFO(file);
    const CaoModel m = load_ok(load_cao_file(kModelDir + "/" + file));
    const std::string text = to_cao_text(m);
    const CaoModel back = load_ok(load_cao(text));
    REQUIRE(back.points.size() == m.points.size());
    for (std::size_t i = 0; i < m.points.size(); ++i) CHECK(back.points[i] == m.points[i]);  // shortest round-trip form
    REQUIRE(back.lines.size() == m.lines.size());
    for (std::size_t i = 0; i < m.lines.size(); ++i) {
      CHECK(back.lines[i].first == m.lines[i].first);
      CHECK(back.lines[i].second == m.lines[i].second);
      CHECK(back.lines[i].name == m.lines[i].name);
    }
    // Faces from lines come out first (the format has no other place for them), the rest in order.
    std::vector<CaoFace> faces = m.faces;
    std::stable_partition(faces.begin(), faces.end(), [](const CaoFace& f) { return !f.lines.empty(); });
    REQUIRE(back.faces.size() == faces.size());
    for (std::size_t i = 0; i < faces.size(); ++i) {
      CHECK(back.faces[i].points == faces[i].points);
      CHECK(back.faces[i].lines == faces[i].lines);
      CHECK(back.faces[i].name == faces[i].name);
    }
    REQUIRE(back.cylinders.size() == m.cylinders.size());
    for (std::size_t i = 0; i < m.cylinders.size(); ++i) {
      CHECK(back.cylinders[i].axis_first == m.cylinders[i].axis_first);
      CHECK(back.cylinders[i].axis_second == m.cylinders[i].axis_second);
      CHECK(back.cylinders[i].radius == m.cylinders[i].radius);
      CHECK(back.cylinders[i].name == m.cylinders[i].name);
    }
    REQUIRE(back.circles.size() == m.circles.size());
    for (std::size_t i = 0; i < m.circles.size(); ++i) {
      CHECK(back.circles[i].radius == m.circles[i].radius);
      CHECK(back.circles[i].centre == m.circles[i].centre);
      CHECK(back.circles[i].on_plane_first == m.circles[i].on_plane_first);
      CHECK(back.circles[i].on_plane_second == m.circles[i].on_plane_second);
      CHECK(back.circles[i].name == m.circles[i].name);
    }
    CHECK(to_cao_text(back) == text);
  }
}

TEST_CASE("describe_prefixes_the_line_number", "[unit][tracker][cao]") {
  CHECK(describe({7, "expected 3 coordinates for point 2, got 2"}) == "line 7: expected 3 coordinates for point 2, got 2");
  CHECK(describe({0, "cannot read file x"}) == "cannot read file x");
}

// ---- rejections, each at the line it names ----

TEST_CASE("load_cao_rejects_a_missing_or_wrong_header", "[unit][tracker][cao]") {
  expect_error("", 1, "expected the header V1, reached the end of the file");
  expect_error("# only a comment\n", 1, "expected the header V1, reached the end of the file");
  expect_error(kTriangle.substr(3), 1, "expected the header V1, got '3'");
  expect_error(with_line(kTriangle, 1, "V2"), 1, "unsupported version 'V2', only V1 is supported");
  expect_error(with_line(kTriangle, 1, "V1 extra"), 1, "unexpected 'extra' after the header V1");
}

TEST_CASE("load_cao_rejects_bad_counts", "[unit][tracker][cao]") {
  expect_error(with_line(kTriangle, 2, "-1"), 2, "the number of points is negative (-1)");
  expect_error(with_line(kTriangle, 2, "2000000"), 2, "the number of points (2000000) exceeds the limit of 1000000");
  expect_error(with_line(kTriangle, 2, "99999999999999999999"), 2, "expected the number of points");
  expect_error(with_line(kTriangle, 2, "3.5"), 2, "expected the number of points, got '3.5'");
  expect_error(with_line(kTriangle, 6, "3 lines"), 6, "expected the number of lines alone on its line");
  expect_error(with_line(kTriangle, 10, "x"), 10, "expected the number of faces from lines, got 'x'");
  expect_error(with_line(kTriangle, 12, "-2"), 12, "the number of faces from points is negative");
  expect_error(with_line(kTriangle, 14, "1000001"), 14, "the number of cylinders (1000001) exceeds the limit");
  expect_error(with_line(kTriangle, 15, "circles"), 15, "expected the number of circles");
}

TEST_CASE("load_cao_rejects_a_model_without_points", "[unit][tracker][cao]") {
  expect_error("V1\n0\n0\n0\n0\n", 2, "the model has no points");
}

TEST_CASE("load_cao_rejects_bad_point_coordinates", "[unit][tracker][cao]") {
  expect_error(with_line(kTriangle, 4, "1 0"), 4, "expected 3 coordinates for point 1, got 2");
  expect_error(with_line(kTriangle, 4, "1 0 0 0"), 4, "unexpected '0' after the 3 coordinates of point 1");
  expect_error(with_line(kTriangle, 4, "1 0 0 // ViSP-style comment"), 4, "unexpected '//'");
  expect_error(with_line(kTriangle, 5, "0 nan 0"), 5, "coordinate 'nan' of point 2 is not finite");
  expect_error(with_line(kTriangle, 5, "0 1 -inf"), 5, "coordinate '-inf' of point 2 is not finite");
  expect_error(with_line(kTriangle, 3, "0 1e999 0"), 3, "coordinate '1e999' of point 0 is not a number");
  expect_error(with_line(kTriangle, 3, "0,5 0 0"), 3, "coordinate '0,5' of point 0 is not a number");
  expect_error(with_line(kTriangle, 3, "0 0x1 0"), 3, "coordinate '0x1' of point 0 is not a number");
  expect_error(with_line(kTriangle, 3, std::string("0 \0 0", 5)), 3, "coordinate '?' of point 0 is not a number");
}

TEST_CASE("load_cao_rejects_a_truncated_file", "[unit][tracker][cao]") {
  // Fewer points than declared: the next section's count is read as a point.
  expect_error(with_line(kTriangle, 2, "4"), 6, "expected 3 coordinates for point 3, got 1");
  expect_error(kTriangle.substr(0, 23), 5, "expected the number of lines, reached the end of the file");
  expect_error("V1\n3\n0 0 0\n", 3, "expected point 1, reached the end of the file");
  expect_error(with_line(kTriangle, 12, "2"), 14, "face 1 (from points) needs at least 3 points, got 0");
  expect_error("V1\n3\n0 0 0\n1 0 0\n0 1 0\n0\n0\n2\n3 0 1 2\n", 9,
               "expected face 1 (from points), reached the end of the file");
}

TEST_CASE("load_cao_rejects_line_index_out_of_range", "[unit][tracker][cao]") {
  expect_error(with_line(kTriangle, 7, "0 3"), 7, "point index 3 of line 0 is out of range (3 points defined)");
  expect_error(with_line(kTriangle, 8, "-1 2"), 8, "point index -1 of line 1 is out of range");
  expect_error(with_line(kTriangle, 8, "1.0 2"), 8, "expected a point index for line 1, got '1.0'");
  expect_error(with_line(kTriangle, 8, "1"), 8, "expected 2 point indices for line 1, got 1");
  expect_error(with_line(kTriangle, 8, "1 2 0"), 8, "expected 2 point indices for line 1, got 3");
  expect_error(with_line(kTriangle, 9, "2 2"), 9, "line 2 joins point 2 to itself");
}

TEST_CASE("load_cao_rejects_bad_attributes", "[unit][tracker][cao]") {
  expect_error(with_line(kTriangle, 7, "0 1 color=red"), 7, "unknown attribute 'color' of line 0");
  expect_error(with_line(kTriangle, 7, "0 1 dist_near=0.1"), 7, "unknown attribute 'dist_near'");
  expect_error(with_line(kTriangle, 7, "0 1 name=a name=b"), 7, "attribute 'name' of line 0 given twice");
  expect_error(with_line(kTriangle, 7, "0 1 useLod=maybe"), 7, "useLod of line 0 must be true, false, 1 or 0");
  expect_error(with_line(kTriangle, 7, "0 1 minLineLengthThreshold=-1"), 7, "must be a non-negative number");
  expect_error(with_line(kTriangle, 13, "3 0 1 2 minPolygonAreaThreshold=inf"), 13, "must be a non-negative number");
  expect_error(with_line(kTriangle, 7, "0 1 name=a 2"), 7, "unexpected '2' after the attributes of line 0");
  expect_error(with_line(kTriangle, 7, "0 1 name=\"abc"), 7, "unterminated quote");
  expect_error(with_line(kTriangle, 7, "0 1 name=a\"b\""), 7, "stray quote");
  expect_error(with_line(kTriangle, 7, std::string("0 1 name=a\x01", 11)), 7, "control character");
}

TEST_CASE("load_cao_rejects_face_index_out_of_range", "[unit][tracker][cao]") {
  expect_error(with_line(kTriangle, 11, "3 0 1 3"), 11, "line index 3 of face 0 (from lines) is out of range (3 lines defined)");
  expect_error(with_line(kTriangle, 13, "3 0 1 3"), 13, "point index 3 of face 0 (from points) is out of range (3 points defined)");
  expect_error(with_line(kTriangle, 13, "3 0 -1 2"), 13, "point index -1 of face 0 (from points) is out of range");
}

TEST_CASE("load_cao_rejects_face_vertex_count_mismatch", "[unit][tracker][cao]") {
  expect_error(with_line(kTriangle, 11, "4 0 1 2"), 11, "expected 4 line indices for face 0 (from lines), got 3");
  expect_error(with_line(kTriangle, 13, "3 0 1 2 0"), 13, "expected 3 point indices for face 0 (from points), got 4");
  expect_error(with_line(kTriangle, 13, "2 0 1"), 13, "face 0 (from points) needs at least 3 points, got 2");
  expect_error(with_line(kTriangle, 11, "2000000 0 1"), 11, "more lines than the limit");
  expect_error(with_line(kTriangle, 13, "name=x"), 13, "expected the number of points of face 0 (from points)");
}

TEST_CASE("load_cao_rejects_degenerate_faces", "[unit][tracker][cao]") {
  expect_error(with_line(kTriangle, 13, "3 0 1 1"), 13, "face 0 (from points) is degenerate: it repeats point 1");
  expect_error(with_line(kTriangle, 11, "3 0 1 0"), 11, "face 0 (from lines) is degenerate: it repeats line 0");
  // Three distinct but collinear points.
  expect_error(with_line(with_line(with_line(kTriangle, 5, "2 0 0"), 10, "0"), 11, ""), 13,
               "face 0 (from points) is degenerate: its points are collinear");
  expect_error(with_line(kTriangle, 5, "2 0 0"), 11, "face 0 (from lines) is degenerate: its points are collinear");
}

TEST_CASE("load_cao_rejects_face_lines_that_do_not_form_one_loop", "[unit][tracker][cao]") {
  // A square 0-1-2-3 with its diagonal 0-2 as line 4.
  const std::string square =
      "V1\n4\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n5\n0 1\n1 2\n2 3\n3 0\n0 2\n1\n4 0 1 2 3\n0\n";
  CHECK(load_ok(load_cao(square)).faces[0].points == std::vector<int>{0, 1, 2, 3});
  expect_error(with_line(square, 14, "4 0 2 1 3"), 14, "line 2 does not continue from point 0");
  expect_error(with_line(square, 14, "3 0 1 2"), 14, "do not close into a loop (it ends at point 3, started at point 0)");
  // 0-1-2, then the diagonal back to 0, then 0-3: passes 0 twice.
  expect_error(with_line(square, 14, "4 0 1 4 3"), 14, "do not close into a loop");
  // Two triangles 0-1-2 and 0-3-4 sharing point 0: the walk closes but is not one simple loop.
  const std::string bowtie =
      "V1\n5\n0 0 0\n1 0 0\n1 1 0\n-1 0 0\n-1 -1 0\n6\n0 1\n1 2\n2 0\n0 3\n3 4\n4 0\n1\n6 0 1 2 3 4 5\n0\n";
  expect_error(bowtie, 16, "pass through a point twice");
}

TEST_CASE("load_cao_rejects_bad_cylinders", "[unit][tracker][cao]") {
  expect_error(with_line(kTriangle, 14, "1\n0 1 0"), 15, "the radius of cylinder 0 must be positive and finite, got '0'");
  expect_error(with_line(kTriangle, 14, "1\n0 1 -0.1"), 15, "must be positive and finite");
  expect_error(with_line(kTriangle, 14, "1\n0 1 nan"), 15, "must be positive and finite");
  expect_error(with_line(kTriangle, 14, "1\n0 1 r"), 15, "expected the radius of cylinder 0, got 'r'");
  expect_error(with_line(kTriangle, 14, "1\n0 5 0.1"), 15, "point index 5 of cylinder 0 is out of range");
  expect_error(with_line(kTriangle, 14, "1\n0 1"), 15, "expected 'point point radius' for cylinder 0, got 2 values");
  expect_error(with_line(kTriangle, 14, "1\n1 1 0.1"), 15, "cylinder 0 is degenerate: its axis has zero length");
}

TEST_CASE("load_cao_rejects_bad_circles", "[unit][tracker][cao]") {
  expect_error(with_line(kTriangle, 15, "1\n0 0 1 2"), 16, "the radius of circle 0 must be positive and finite");
  expect_error(with_line(kTriangle, 15, "1\ninf 0 1 2"), 16, "the radius of circle 0 must be positive and finite");
  expect_error(with_line(kTriangle, 15, "1\n0.1 0 1 3"), 16, "point index 3 of circle 0 is out of range");
  expect_error(with_line(kTriangle, 15, "1\n0.1 0 1"), 16, "expected 'radius centre point point' for circle 0, got 3 values");
  expect_error(with_line(kTriangle, 15, "1\n0.1 0 1 1"), 16, "circle 0 is degenerate: its three points do not span a plane");
}

TEST_CASE("load_cao_rejects_trailing_garbage", "[unit][tracker][cao]") {
  expect_error(kTriangle + "\n# fine\n7\n", 18, "unexpected '7' after the last section (circles)");
  expect_error(kTriangle + "load(\"x.cao\")\n", 16, "after the last section");
  CHECK(load_cao(kTriangle + "\n   # trailing comments and blanks are fine\n\n").model.has_value());
}
