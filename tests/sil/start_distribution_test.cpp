// The random starts of the basin benchmark: every drawn pose has its optical axis at the drawn tilt
// from the plane normal toward the drawn azimuth, its roll about that axis, the look-at point on
// the axis at the drawn distance, and the whole object in the image with the margin (checked by an
// independent pinhole projection); the draws follow from the seed alone.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "vservo/sil/start_distribution.hpp"
#include "vservo/sim/planar_shapes.hpp"

using namespace vservo;

namespace {

constexpr double kDegree = M_PI / 180.0;

struct CameraInObject {
  Eigen::Matrix3d oRc;
  Eigen::Vector3d centre;
};

CameraInObject camera_in_object(const Pose<double>& cMo) {
  const Pose<double> oMc = cMo.inverse();
  return {oMc.linear(), oMc.translation()};
}

// Every vertex of the complex shape projected by the default pinhole at least margin px inside.
bool complex_shape_inside(const Pose<double>& cMo, double margin) {
  const CameraIntrinsics k;
  const std::vector<Eigen::Vector2d> shape = sim::complex_shape();
  return std::all_of(shape.begin(), shape.end(), [&](const Eigen::Vector2d& v) {
    const Eigen::Vector3d c = cMo * Eigen::Vector3d(v.x(), v.y(), 0.0);
    const double u = k.u0 + k.px * c.x() / c.z();
    const double w = k.v0 + k.py * c.y() / c.z();
    return c.z() > 0.0 && u >= margin && u <= k.width - 1 - margin && w >= margin && w <= k.height - 1 - margin;
  });
}

}  // namespace

TEST_CASE("drawn_starts_have_the_drawn_tilt_roll_distance_and_show_the_object") {
  const sil::Scenario scenario;  // the complex shape, the default camera
  const sil::ObjectInView in_view(scenario);
  const sil::StartDistribution d;
  for (int k = 0; k < 60; ++k) {
    const sil::CameraStart s = sil::draw_start(in_view, d, 7, k);
    const CameraInObject cam = camera_in_object(s.cMo);
    const Eigen::Vector3d axis = cam.oRc.col(2);
    const double tilt = s.tilt_deg * kDegree;
    const double azimuth = s.azimuth_deg * kDegree;
    const double roll = s.roll_deg * kDegree;
    CHECK(std::acos(std::clamp(axis.z(), -1.0, 1.0)) == Approx(tilt).margin(1e-9));
    CHECK((axis - Eigen::Vector3d(std::sin(tilt) * std::cos(azimuth), std::sin(tilt) * std::sin(azimuth),
                                  std::cos(tilt))).norm() < 1e-12);
    // The roll: the camera's x axis is the minimal rotation's x axis turned by ρ about the axis.
    const Eigen::Matrix3d minimal =
        rotation_exp<double>(tilt * Eigen::Vector3d(-std::sin(azimuth), std::cos(azimuth), 0.0));
    CHECK((cam.oRc.col(0) - (std::cos(roll) * minimal.col(0) + std::sin(roll) * minimal.col(1))).norm() < 1e-12);
    const Eigen::Vector3d look_at(s.look_at.x(), s.look_at.y(), 0.0);
    CHECK((cam.centre + s.distance * axis - look_at).norm() < 1e-12);
    CHECK(s.tilt_deg >= 0.0);
    CHECK(s.tilt_deg <= d.tilt_max_deg);
    CHECK(std::abs(s.roll_deg) <= d.roll_max_deg);
    CHECK(s.distance >= d.distance_min);
    CHECK(s.distance <= d.distance_max);
    CHECK(s.look_at.norm() <= d.look_at_radius);
    CHECK(complex_shape_inside(s.cMo, d.margin_px));
  }
}

TEST_CASE("the_same_seed_draws_the_same_starts_and_another_seed_others") {
  const sil::Scenario scenario;
  const sil::ObjectInView in_view(scenario);
  const sil::StartDistribution d;
  for (int k = 0; k < 5; ++k) {
    const sil::CameraStart a = sil::draw_start(in_view, d, 3, k);
    const sil::CameraStart b = sil::draw_start(in_view, d, 3, k);
    const sil::CameraStart c = sil::draw_start(in_view, d, 4, k);
    CHECK(a.cMo.matrix() == b.cMo.matrix());
    CHECK(a.tilt_deg == b.tilt_deg);
    CHECK(a.cMo.matrix() != c.cMo.matrix());
  }
}

TEST_CASE("no_tilt_no_roll_at_the_origin_is_the_fronto_parallel_view") {
  const Pose<double> cMo = sil::camera_start_pose(0.0, 123.0, 0.0, 0.5, Eigen::Vector2d::Zero());
  CHECK((cMo.linear() - Eigen::Matrix3d::Identity()).norm() < 1e-15);
  CHECK((cMo.translation() - Eigen::Vector3d(0.0, 0.0, 0.5)).norm() < 1e-15);
}

TEST_CASE("a_distribution_that_cannot_show_the_object_is_refused") {
  const sil::Scenario scenario;
  const sil::ObjectInView in_view(scenario);
  sil::StartDistribution d;
  d.distance_min = 0.10;  // the 21 cm object is wider than the view at 0.1–0.12 m
  d.distance_max = 0.12;
  d.max_draws = 50;
  CHECK_THROWS_AS(sil::draw_start(in_view, d, 1, 0), std::runtime_error);
}
