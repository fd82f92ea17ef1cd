// The initial pose from 2D–3D correspondences: exact recovery from exact projections, a stated
// accuracy under pixel noise, and a refusal for every degenerate input.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>

#include <opencv2/calib3d.hpp>

#include "vservo/tracker/pose_from_points.hpp"

using namespace vservo;
using namespace vservo::tracker;

namespace {

Pose<double> make_pose(const Eigen::Vector3d& t, const Eigen::Vector3d& tu) {
  Pose<double> p = Pose<double>::Identity();
  p.translation() = t;
  p.linear() = rotation_exp(tu);
  return p;
}

// The 8 corners of a 0.2 m cube centred on the object origin (not coplanar).
std::vector<Eigen::Vector3d> cube_corners() {
  std::vector<Eigen::Vector3d> corners;
  for (int i = 0; i < 8; ++i) corners.emplace_back(i & 1 ? 0.1 : -0.1, i & 2 ? 0.1 : -0.1, i & 4 ? 0.1 : -0.1);
  return corners;
}

// Pinhole projection, and through cv::projectPoints when the camera has distortion.
std::vector<PointCorrespondence> project(const std::vector<Eigen::Vector3d>& model, const Pose<double>& cMo,
                                         const CameraIntrinsics& camera) {
  std::vector<PointCorrespondence> out;
  for (const Eigen::Vector3d& p : model) {
    const Eigen::Vector3d c = cMo * p;
    out.push_back({p, Eigen::Vector2d(camera.px * c.x() / c.z() + camera.u0, camera.py * c.y() / c.z() + camera.v0)});
  }
  if (camera.has_distortion()) {
    std::vector<cv::Point3d> object;
    for (const Eigen::Vector3d& p : model) object.emplace_back(p.x(), p.y(), p.z());
    const Eigen::Vector3d tu = theta_u(Eigen::Matrix3d(cMo.linear()));
    const Eigen::Vector3d t = cMo.translation();
    std::vector<cv::Point2d> pixels;
    cv::projectPoints(object, cv::Vec3d(tu.x(), tu.y(), tu.z()), cv::Vec3d(t.x(), t.y(), t.z()), camera.camera_matrix(),
                      camera.distortion, pixels);
    for (std::size_t i = 0; i < pixels.size(); ++i) out[i].pixel = Eigen::Vector2d(pixels[i].x, pixels[i].y);
  }
  return out;
}

double translation_error(const Pose<double>& a, const Pose<double>& b) { return (a.translation() - b.translation()).norm(); }
double rotation_error(const Pose<double>& a, const Pose<double>& b) {
  return theta_u(Eigen::Matrix3d(a.linear().transpose() * b.linear())).norm();
}

const Pose<double> kTruth = make_pose({0.05, -0.02, 0.6}, {0.2, -0.3, 0.1});

}  // namespace

TEST_CASE("pose_from_points_recovers_a_known_pose_from_exact_projections", "[unit][tracker][pose]") {
  const CameraIntrinsics camera;
  // Exact projections: Levenberg–Marquardt stops at the optimum, which is the true pose up to its
  // stopping tolerance; 1e-6 m / 1e-6 rad is far below anything the tracker can see (a micrometre
  // at 0.6 m is 1e-3 px).
  SECTION("a cube, not coplanar") {
    const PoseFromPointsResult r = pose_from_points(project(cube_corners(), kTruth, camera), camera);
    INFO(r.error);
    REQUIRE(r.pose.has_value());
    CHECK(translation_error(*r.pose, kTruth) < 1e-6);
    CHECK(rotation_error(*r.pose, kTruth) < 1e-6);
    CHECK(r.rms_reprojection_px < 1e-6);
  }
  SECTION("four coplanar points, the minimum") {
    const std::vector<Eigen::Vector3d> square = {{-0.1, -0.1, 0}, {0.1, -0.1, 0}, {0.1, 0.1, 0}, {-0.1, 0.1, 0}};
    const PoseFromPointsResult r = pose_from_points(project(square, kTruth, camera), camera);
    INFO(r.error);
    REQUIRE(r.pose.has_value());
    CHECK(translation_error(*r.pose, kTruth) < 1e-6);
    CHECK(rotation_error(*r.pose, kTruth) < 1e-6);
  }
  SECTION("with lens distortion") {
    CameraIntrinsics distorted;
    distorted.distortion = {-0.2, 0.05, 0.001, -0.001, 0.0};
    const PoseFromPointsResult r = pose_from_points(project(cube_corners(), kTruth, distorted), distorted);
    INFO(r.error);
    REQUIRE(r.pose.has_value());
    CHECK(translation_error(*r.pose, kTruth) < 1e-6);
    CHECK(rotation_error(*r.pose, kTruth) < 1e-6);
  }
}

TEST_CASE("pose_from_points_degrades_gracefully_with_half_a_pixel_of_noise", "[unit][tracker][pose]") {
  // σ = 0.5 px of Gaussian noise on each coordinate of the 8 cube corners. solvePnP's refinement
  // minimises the reprojection error, the maximum-likelihood estimate under such noise, so to first
  // order its error covariance is the Cramér–Rao bound σ² (JᵀJ)⁻¹, J the Jacobian of the 16 pixel
  // coordinates with respect to (δt, δω), the pose perturbed as t + δt, R exp([δω]×). Over 200
  // trials the root-mean-square errors must match the bound's within −20 %/+25 % (their sampling
  // spread is about 5 %; the rest is room for second-order effects), and the mean residual must
  // be σ √((2N − 6)/N) ≈ 0.56 px within 10 % (the residual has 2N − 6 degrees of freedom).
  const CameraIntrinsics camera;
  const std::vector<Eigen::Vector3d> model = cube_corners();
  constexpr double kSigma = 0.5;

  Eigen::Matrix<double, 16, 6> jacobian;
  const std::vector<PointCorrespondence> exact = project(model, kTruth, camera);
  for (int k = 0; k < 6; ++k) {
    constexpr double h = 1e-6;  // central differences: error O(h²) relative
    Eigen::Matrix<double, 6, 1> d = Eigen::Matrix<double, 6, 1>::Zero();
    d[k] = h;
    const auto perturbed = [&](double sign) {
      Pose<double> p = kTruth;
      p.translation() += sign * d.head<3>();
      p.linear() = Eigen::Matrix3d(kTruth.linear()) * rotation_exp(Eigen::Vector3d(sign * d.tail<3>()));
      return project(model, p, camera);
    };
    const std::vector<PointCorrespondence> plus = perturbed(1.0), minus = perturbed(-1.0);
    for (int i = 0; i < 8; ++i) {
      const Eigen::Vector2d g = (plus[static_cast<std::size_t>(i)].pixel - minus[static_cast<std::size_t>(i)].pixel) / (2.0 * h);
      jacobian(2 * i, k) = g.x();
      jacobian(2 * i + 1, k) = g.y();
    }
  }
  const Eigen::Matrix<double, 6, 6> covariance = kSigma * kSigma * (jacobian.transpose() * jacobian).inverse();
  const double bound_t = std::sqrt(covariance.topLeftCorner<3, 3>().trace());
  const double bound_r = std::sqrt(covariance.bottomRightCorner<3, 3>().trace());

  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, kSigma);
  constexpr int kTrials = 200;
  double sum_t2 = 0.0, sum_r2 = 0.0, sum_rms = 0.0;
  for (int trial = 0; trial < kTrials; ++trial) {
    std::vector<PointCorrespondence> c = exact;
    for (PointCorrespondence& p : c) p.pixel += Eigen::Vector2d(noise(rng), noise(rng));
    const PoseFromPointsResult r = pose_from_points(c, camera);
    INFO(r.error);
    REQUIRE(r.pose.has_value());
    sum_t2 += std::pow(translation_error(*r.pose, kTruth), 2);
    sum_r2 += std::pow(rotation_error(*r.pose, kTruth), 2);
    sum_rms += r.rms_reprojection_px;
  }
  const double rms_t = std::sqrt(sum_t2 / kTrials), rms_r = std::sqrt(sum_r2 / kTrials), mean_rms = sum_rms / kTrials;
  WARN("0.5 px noise, " << kTrials << " trials: rms translation error " << rms_t << " m (bound " << bound_t
                        << "), rms rotation error " << rms_r << " rad (bound " << bound_r << "), mean residual "
                        << mean_rms << " px");
  CHECK(rms_t > 0.8 * bound_t);
  CHECK(rms_t < 1.25 * bound_t);
  CHECK(rms_r > 0.8 * bound_r);
  CHECK(rms_r < 1.25 * bound_r);
  CHECK(mean_rms == Approx(kSigma * std::sqrt((16.0 - 6.0) / 8.0)).epsilon(0.1));
}

TEST_CASE("pose_from_points_rejects_degenerate_input", "[unit][tracker][pose]") {
  const CameraIntrinsics camera;
  const std::vector<PointCorrespondence> good = project(cube_corners(), kTruth, camera);
  const auto expect_error = [&](const std::vector<PointCorrespondence>& c, const std::string& message) {
    const PoseFromPointsResult r = pose_from_points(c, camera);
    CHECK_FALSE(r.pose.has_value());
    CHECK_THAT(r.error, Catch::Matchers::Contains(message));
  };
  expect_error({}, "at least 4 correspondences, got 0");
  expect_error({good.begin(), good.begin() + 3}, "at least 4 correspondences, got 3");

  std::vector<PointCorrespondence> c = good;
  c[5].pixel.x() = std::numeric_limits<double>::quiet_NaN();
  expect_error(c, "correspondence 5 is not finite");

  c = good;
  c[6].object = c[2].object;
  expect_error(c, "correspondences 2 and 6 are the same model point");

  // Four points along one edge direction of the cube, at different depths.
  const std::vector<Eigen::Vector3d> line = {{0, 0, -0.1}, {0, 0, 0}, {0, 0, 0.1}, {0, 0, 0.2}};
  expect_error(project(line, kTruth, camera), "the model points lie on one line");

  c = good;
  for (std::size_t i = 0; i < c.size(); ++i) c[i].pixel = Eigen::Vector2d(100.0 + 10.0 * static_cast<double>(i), 200.0);
  expect_error(c, "the image points lie on one line");

  c = good;
  c[3].object = Eigen::Vector3d(0.1, 0.1, std::numeric_limits<double>::infinity());
  expect_error(c, "correspondence 3 is not finite");
}

TEST_CASE("pose_from_points_recovers_a_half_turn_about_the_optical_axis", "[unit][tracker][pose]") {
  // The view turned by π about the optical axis: θ = π is where θu parametrisations break down.
  const CameraIntrinsics camera;
  const Pose<double> turned = make_pose({0, 0, 0}, {0, 0, M_PI}) * kTruth;
  const PoseFromPointsResult r = pose_from_points(project(cube_corners(), turned, camera), camera);
  INFO(r.error);
  REQUIRE(r.pose.has_value());
  CHECK(translation_error(*r.pose, turned) < 1e-6);
  CHECK(rotation_error(*r.pose, turned) < 1e-6);
}
