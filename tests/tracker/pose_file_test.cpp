// .pos files: ViSP's vpPoseVector text read into cMo and written back.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <fstream>

#include "vservo/tracker/pose_file.hpp"

using namespace vservo;
using namespace vservo::tracker;

namespace {

std::string temp_path(const std::string& name) {
  const char* dir = std::getenv("TMPDIR");
  return std::string(dir ? dir : "/tmp") + "/vservo_pose_" + name;
}

Pose<double> make_pose(const Eigen::Vector3d& t, const Eigen::Vector3d& tu) {
  Pose<double> p = Pose<double>::Identity();
  p.translation() = t;
  p.linear() = rotation_exp(tu);
  return p;
}

void expect_error(const std::string& text, const std::string& message) {
  const PoseFileResult r = parse_pose_text(text);
  INFO(text);
  CHECK_FALSE(r.pose.has_value());
  CHECK_THAT(r.error, Catch::Matchers::Contains(message));
}

}  // namespace

TEST_CASE("pose_file_round_trips_within_1e-12", "[unit][tracker][pose]") {
  // θ from 0 through the small-angle branch of theta_u to just below π, where the axis comes from
  // the symmetric part of R. Both maps are accurate to a few ulps of 1 (~1e-15); 1e-12 leaves
  // three orders of margin and still catches a value written with too few digits (%g gives 1e-6).
  const Pose<double> poses[] = {
      make_pose({0.0, 0.0, 0.5}, {0.0, 0.0, 0.0}),
      make_pose({0.0123456789, -0.0987654321, 0.654321}, {1e-9, -2e-9, 3e-9}),
      make_pose({-0.1, 0.2, 1.5}, {0.2, -0.3, 0.1}),
      make_pose({1.0 / 3.0, 2.0 / 3.0, 4.0 / 3.0}, {2.0, 1.0, -0.5}),
      make_pose({0.0, 0.0, 2.0}, Eigen::Vector3d(1.0, 2.0, 2.0).normalized() * (M_PI - 1e-7)),
  };
  int i = 0;
  for (const Pose<double>& cMo : poses) {
    INFO("pose " << i);
    const std::string path = temp_path(std::to_string(i++) + ".pos");
    REQUIRE(save_pose_file(cMo, path).empty());
    const PoseFileResult back = load_pose_file(path);
    INFO(back.error);
    REQUIRE(back.pose.has_value());
    CHECK((back.pose->translation() - cMo.translation()).norm() == 0.0);  // shortest round-trip digits
    CHECK((back.pose->linear() - cMo.linear()).norm() < 1e-12);
  }
}

TEST_CASE("parse_pose_text_reads_visp_column_layout_with_comments", "[unit][tracker][pose]") {
  const PoseFileResult r = parse_pose_text(
      "# cMo written by ViSP's vpPoseVector, one value a line\n0.1\n-0.2\n+0.5   # tz\n\n0\r\n0\n1.5707963267948966\n");
  INFO(r.error);
  REQUIRE(r.pose.has_value());
  CHECK(r.error.empty());
  CHECK(r.pose->translation() == Eigen::Vector3d(0.1, -0.2, 0.5));
  // A quarter turn about z maps x to y.
  CHECK((r.pose->linear() * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm() < 1e-15);
}

TEST_CASE("parse_pose_text_reads_one_line", "[unit][tracker][pose]") {
  const PoseFileResult r = parse_pose_text("0 0 0.5 0 0 0");
  REQUIRE(r.pose.has_value());
  CHECK(r.pose->matrix() == make_pose({0, 0, 0.5}, {0, 0, 0}).matrix());
}

TEST_CASE("parse_pose_text_rejects_malformed_poses", "[unit][tracker][pose]") {
  expect_error("", "line 1: expected 6 numbers (tx ty tz θux θuy θuz), got 0");
  expect_error("# nothing\n", "line 2: expected 6 numbers");
  expect_error("0 0 0.5\n0 0\n", "line 3: expected 6 numbers (tx ty tz θux θuy θuz), got 5");
  expect_error("0 0 0.5 0 0 0\n7\n", "line 2: unexpected '7' after the 6 numbers of the pose");
  expect_error("0 0 x 0 0 0", "line 1: expected a number, got 'x'");
  expect_error("0 0 0.5\n0 nan 0", "line 2: the number 'nan' is not finite");
  expect_error("0 0 0.5 0 0 1e999", "line 1: expected a number, got '1e999'");
  expect_error("0,1 0 0.5 0 0 0", "line 1: expected a number, got '0,1'");
  expect_error("0 0 0.5 0 0 1e200", "the rotation θu is too large");
}

TEST_CASE("pose_files_report_unreadable_and_unwritable_paths", "[unit][tracker][pose]") {
  const PoseFileResult r = load_pose_file("/nonexistent/cMo.pos");
  CHECK_FALSE(r.pose.has_value());
  CHECK_THAT(r.error, Catch::Matchers::Contains("/nonexistent/cMo.pos: cannot read pose file"));
  CHECK_THAT(save_pose_file(Pose<double>::Identity(), "/nonexistent/cMo.pos"), Catch::Matchers::Contains("cannot write"));
  std::ofstream(temp_path("bad.pos")) << "1 2 3\n";
  CHECK_THAT(load_pose_file(temp_path("bad.pos")).error, Catch::Matchers::Contains("vservo_pose_bad.pos: line 2: expected 6 numbers"));
}
