// PoseOverlay: the measured model in green and the desired one in blue where the model's visible
// edges project, "lost" in red without a measured pose, the strip's thumbnails and the files.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "vservo/runner/pose_overlay.hpp"
#include "vservo/tracker/cao_model.hpp"

using namespace vservo;
using runner::PoseOverlay;

namespace {

tracker::CaoModel cube() {
  const tracker::CaoLoadResult loaded = tracker::load_cao_file(std::string(VSERVO_MODEL_DIR) + "/cube.cao");
  REQUIRE(loaded.model);
  return *loaded.model;
}

Pose<double> pose(const Eigen::Vector3d& t, double angle, const Eigen::Vector3d& axis) {
  Pose<double> p = Pose<double>::Identity();
  p.linear() = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
  p.translation() = t;
  return p;
}

// The cube on the left of the image, and the desired one on the right: their drawings apart.
const Pose<double> kMeasured = pose({-0.15, 0.0, 0.9}, 0.5, {1.0, 1.0, 0.0});
const Pose<double> kDesired = pose({0.15, 0.02, 0.9}, 0.4, {1.0, -1.0, 0.3});

struct EdgeMidpoints {
  std::vector<cv::Point> visible, hidden;
};

// Midpoints of the cube's edges in the image, computed here from the model alone: an edge is seen
// when one of its two faces turns its outside to the camera (the cube is convex: nothing hides it).
EdgeMidpoints edge_midpoints(const tracker::CaoModel& model, const Pose<double>& cMo, const CameraIntrinsics& camera) {
  EdgeMidpoints out;
  const auto facing = [&](const tracker::CaoFace& face) {
    const Eigen::Vector3d a = cMo * model.points[static_cast<std::size_t>(face.points[0])];
    const Eigen::Vector3d b = cMo * model.points[static_cast<std::size_t>(face.points[1])];
    const Eigen::Vector3d c = cMo * model.points[static_cast<std::size_t>(face.points[2])];
    return (b - a).cross(c - b).dot(-a) > 0.0;
  };
  std::vector<std::pair<int, int>> done;
  for (const tracker::CaoFace& face : model.faces) {
    for (std::size_t k = 0; k < face.points.size(); ++k) {
      const int i = face.points[k];
      const int j = face.points[(k + 1) % face.points.size()];
      const std::pair<int, int> edge{std::min(i, j), std::max(i, j)};
      if (std::find(done.begin(), done.end(), edge) != done.end()) continue;
      done.push_back(edge);
      bool seen = false;
      for (const tracker::CaoFace& other : model.faces) {
        const auto& p = other.points;
        const bool has_both = std::find(p.begin(), p.end(), i) != p.end() && std::find(p.begin(), p.end(), j) != p.end();
        if (has_both && facing(other)) seen = true;
      }
      const Eigen::Vector3d m =
          cMo * (0.5 * (model.points[static_cast<std::size_t>(i)] + model.points[static_cast<std::size_t>(j)]));
      const cv::Point pixel(static_cast<int>(std::lround(camera.u0 + camera.px * m.x() / m.z())),
                            static_cast<int>(std::lround(camera.v0 + camera.py * m.y() / m.z())));
      (seen ? out.visible : out.hidden).push_back(pixel);
    }
  }
  return out;
}

bool green(const cv::Vec3b& v) { return v[1] > v[0] + 60 && v[1] > v[2] + 60; }
bool blue(const cv::Vec3b& v) { return v[0] > v[1] + 60 && v[0] > v[2] + 60; }
bool red(const cv::Vec3b& v) { return v[2] > v[0] + 60 && v[2] > v[1] + 60; }

measurement::Observation measured(const Pose<double>& cMo) {
  measurement::Observation o;
  o.kind = measurement::ObservationKind::pose;
  o.valid = true;
  o.cMo = cMo;
  return o;
}

std::string fresh_dir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(VSERVO_TEST_TMP) / name;
  std::filesystem::remove_all(dir);
  return dir.string();
}

const cv::Mat1b kGrey(480, 640, static_cast<unsigned char>(128));

}  // namespace

TEST_CASE("picture_draws_the_measured_model_green_and_the_desired_blue_on_their_visible_edges") {
  const CameraIntrinsics camera;
  PoseOverlay overlay(cube(), camera, kDesired, fresh_dir("overlay_colours"));
  const cv::Mat3b picture = overlay.picture(kGrey, measured(kMeasured));
  REQUIRE(picture.size() == kGrey.size());
  const EdgeMidpoints now = edge_midpoints(cube(), kMeasured, camera);
  const EdgeMidpoints goal = edge_midpoints(cube(), kDesired, camera);
  REQUIRE(now.visible.size() >= 9);  // three faces seen: 9 edges
  REQUIRE(goal.visible.size() >= 9);
  for (const cv::Point& p : now.visible) {
    INFO("measured edge midpoint " << p << ": " << picture(p));
    CHECK(green(picture(p)));
  }
  for (const cv::Point& p : goal.visible) {
    INFO("desired edge midpoint " << p << ": " << picture(p));
    CHECK(blue(picture(p)));
  }
  // Hidden edges are not drawn; nor is anything far from the models (the image's corners).
  for (const cv::Point& p : now.hidden) {
    INFO("hidden edge midpoint " << p << ": " << picture(p));
    CHECK_FALSE(green(picture(p)));
  }
  CHECK(picture(470, 630) == cv::Vec3b(128, 128, 128));
  CHECK(picture(5, 630) == cv::Vec3b(128, 128, 128));
}

TEST_CASE("picture_of_a_lost_image_draws_no_measured_model_and_a_red_label") {
  const CameraIntrinsics camera;
  PoseOverlay overlay(cube(), camera, kDesired, fresh_dir("overlay_lost"));
  measurement::Observation lost = measured(kMeasured);
  lost.valid = false;
  const cv::Mat3b picture = overlay.picture(kGrey, lost);
  int green_pixels = 0;
  int red_pixels = 0;
  for (int y = 0; y < picture.rows; ++y) {
    for (int x = 0; x < picture.cols; ++x) green_pixels += green(picture(y, x)), red_pixels += red(picture(y, x));
  }
  CHECK(green_pixels == 0);
  CHECK(red_pixels > 50);
  for (const cv::Point& p : edge_midpoints(cube(), kDesired, camera).visible) CHECK(blue(picture(p)));
}

TEST_CASE("finish_writes_the_video_and_a_strip_of_six_thumbnails_whatever_the_run_length") {
  const CameraIntrinsics camera;
  for (const int images : {40, 400}) {
    const std::string dir = fresh_dir("overlay_run_" + std::to_string(images));
    PoseOverlay overlay(cube(), camera, kDesired, dir, 50.0);
    // From kMeasured to kDesired, the displacement shrinking by 0.8 an image; image 7 lost.
    const Pose<double> start = kDesired.inverse() * kMeasured;  // c*Mo⁻¹ cMo
    const Eigen::AngleAxisd rotation(start.linear());
    for (int k = 0; k < images; ++k) {
      const double f = std::pow(0.8, k);
      const Pose<double> step = pose(f * start.translation(), f * rotation.angle(), rotation.axis());
      source::Frame frame;
      frame.index = k;
      frame.image = kGrey;
      runner::IterationRecord record;
      record.iteration = k;
      measurement::Observation o = measured(kDesired * step);
      o.valid = k != 7;
      overlay.observe(frame, o, record);
    }
    const std::vector<std::string> written = overlay.finish();
    REQUIRE(written == std::vector<std::string>{dir + "/overlay.avi", dir + "/overlay_strip.png"});
    for (const std::string& path : written) CHECK(std::filesystem::file_size(path) > 0);
    // First, ½, ¼, ⅛, 1/16 of the displacement left, last: six thumbnails of 320 × 240.
    const cv::Mat strip = cv::imread(dir + "/overlay_strip.png");
    CHECK(strip.cols == 6 * PoseOverlay::kThumbnailWidth + 5 * PoseOverlay::kStripGap);
    CHECK(strip.rows == 240);
    cv::VideoCapture video(dir + "/overlay.avi", cv::CAP_OPENCV_MJPEG);
    REQUIRE(video.isOpened());
    CHECK(static_cast<int>(video.get(cv::CAP_PROP_FRAME_COUNT)) == images);
    cv::Mat first;
    REQUIRE(video.read(first));
    CHECK(first.size() == kGrey.size());
  }
}

TEST_CASE("finish_without_an_image_writes_nothing") {
  PoseOverlay overlay(cube(), CameraIntrinsics{}, kDesired, fresh_dir("overlay_empty"));
  CHECK(overlay.finish().empty());
}

TEST_CASE("observe_names_the_video_when_an_image_changes_size") {
  const std::string dir = fresh_dir("overlay_sizes");
  PoseOverlay overlay(cube(), CameraIntrinsics{}, kDesired, dir);
  source::Frame frame;
  frame.image = kGrey;
  overlay.observe(frame, measured(kMeasured), {});
  frame.image = cv::Mat1b(240, 320, static_cast<unsigned char>(128));
  CHECK_THROWS_WITH(overlay.observe(frame, measured(kMeasured), {}), Catch::Contains("overlay.avi"));
}

TEST_CASE("constructor_names_the_video_it_cannot_write") {
  const std::string dir = fresh_dir("overlay_unwritable");
  std::filesystem::create_directories(dir + "/overlay.avi");  // a folder where the file should go
  CHECK_THROWS_WITH(PoseOverlay(cube(), CameraIntrinsics{}, kDesired, dir), Catch::Contains("overlay.avi"));
}
