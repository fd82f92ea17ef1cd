// PlanePoseFromMoments: the pose cMc* of the camera relative to its desired pose, from the moments
// of a planar object seen fronto-parallel at depth Z* in the desired image. The oracle: the object's
// polygon placed on the plane Z = Z* of the desired camera frame, projected into the current camera
// for a known cMc*; polygon_moments of the projected polygon are the exact current moments.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "vservo/common/polygon_moments.hpp"
#include "vservo/common/se3.hpp"
#include "vservo/common/warped_moments.hpp"
#include "vservo/core/moment_servo.hpp"
#include "vservo/core/plane_pose_from_moments.hpp"
#include "vservo/sim/planar_shapes.hpp"

using namespace vservo;

namespace {

constexpr double kDepth = 0.5;  // Z*, m

using Ring = std::vector<Eigen::Vector2d>;

// The object's vertices (X, Y) at (X, Y, Z*) in the desired camera frame, projected by cMc*.
MomentSet<double> image_moments(const Pose<double>& c_M_desired, const Ring& ring) {
  std::vector<double> x, y;
  for (const Eigen::Vector2d& v : ring) {
    const Eigen::Vector3d p = c_M_desired * Eigen::Vector3d(v.x(), v.y(), kDepth);
    REQUIRE(p.z() > 0.05);
    x.push_back(p.x() / p.z());
    y.push_back(p.y() / p.z());
  }
  return polygon_moments(x.data(), y.data(), x.size());
}

MomentSet<double> desired_moments(const Ring& ring) { return image_moments(Pose<double>::Identity(), ring); }

// cMc* for a camera that turned by `tilt` about an axis in the image plane at azimuth `azimuth`,
// orbiting the object's centre (0, 0, Z*) so that it stays in view, rolled by `roll` about its
// optical axis, then moved by `offset` (in the desired frame).
Pose<double> camera_displacement(double tilt, double azimuth, double roll, const Eigen::Vector3d& offset) {
  const Eigen::Matrix3d turn = rotation_exp<double>(tilt * Eigen::Vector3d(std::cos(azimuth), std::sin(azimuth), 0.0));
  Pose<double> desired_M_c = Pose<double>::Identity();
  desired_M_c.linear() = turn * rotation_exp<double>(Eigen::Vector3d(0.0, 0.0, roll));
  desired_M_c.translation() = Eigen::Vector3d(0.0, 0.0, kDepth) - turn * Eigen::Vector3d(0.0, 0.0, kDepth) + offset;
  return desired_M_c.inverse();
}

// Twenty displacements with a fixed seed: tilt 30°–45°, any azimuth and roll in ±180°, offsets of
// up to 3 cm on each axis.
std::vector<Pose<double>> random_displacements(unsigned seed, int count) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<Pose<double>> poses;
  for (int k = 0; k < count; ++k) {
    const double tilt = (37.5 + 7.5 * unit(rng)) * M_PI / 180.0;
    const double azimuth = M_PI * unit(rng);
    const double roll = M_PI * unit(rng);
    const Eigen::Vector3d offset(0.03 * unit(rng), 0.03 * unit(rng), 0.03 * unit(rng));
    poses.push_back(camera_displacement(tilt, azimuth, roll, offset));
  }
  return poses;
}

double rotation_error(const Eigen::Matrix3d& estimated, const Pose<double>& truth) {
  return theta_u<double>(Eigen::Matrix3d(estimated.transpose() * truth.linear())).norm();
}

double translation_error(const Eigen::Vector3d& estimated, const Pose<double>& truth) {
  return (estimated - truth.translation() / kDepth).norm();
}

// The current moments the warp model itself predicts for cMc* (orders 0 … 4; the estimator reads
// no others): the desired moments in their centroid frame warped by the true homography between
// the frames, brought back to image coordinates. The current frame depends on the predicted moments,
// so it is found by a fixed-point iteration (it moves by the model's truncation, ~1e-5 of the
// object's size, and settles to rounding in a few passes). The estimator sees data its model fits
// exactly, so whatever error remains is the solver's.
MomentSet<double> model_moments(const Pose<double>& c_M_desired, const MomentSet<double>& desired,
                                const MomentSet<double>& start) {
  auto frame_of = [](const MomentSet<double>& m) {
    MomentFrame<double> f;
    f.x0 = m(1, 0) / m(0, 0);
    f.y0 = m(0, 1) / m(0, 0);
    f.r = std::sqrt(m(0, 0));
    return f;
  };
  const MomentFrame<double> fd = frame_of(desired);
  const MomentSet<double> framed_desired = moments_in_frame(desired, fd.x0, fd.y0, fd.r);
  Eigen::Matrix3d h = c_M_desired.linear();
  h.col(2) += c_M_desired.translation() / kDepth;
  MomentSet<double> current = start;
  for (int pass = 0; pass < 8; ++pass) {
    const MomentFrame<double> fc = frame_of(current);
    Eigen::Matrix3d framed = fc.matrix() * h * fd.inverse_matrix();
    framed /= framed(2, 2);
    HomographyEntries<double> entries;
    for (std::size_t k = 0; k < 8; ++k) entries[k] = framed(static_cast<Eigen::Index>(k / 3), static_cast<Eigen::Index>(k % 3));
    const auto predicted = warped_moments(entries, framed_desired);
    MomentSet<double> in_frame;
    for_each_moment(kWarpedOrder, [&](int, int, int index) {
      in_frame.m[static_cast<std::size_t>(index)] = predicted[static_cast<std::size_t>(index)];
    });
    // x = r x' + x0: the frame x' = (x − (−x0/r)) / (1/r) of the image coordinates.
    current = moments_in_frame(in_frame, -fc.x0 / fc.r, -fc.y0 / fc.r, 1.0 / fc.r);
    for_each_moment(kMaxMomentOrder, [&](int i, int j, int index) {
      if (i + j > kWarpedOrder) current.m[static_cast<std::size_t>(index)] = 0.0;
    });
  }
  return current;
}

}  // namespace

TEST_CASE("estimate_of_the_desired_moments_is_the_identity_pose", "[plane_pose]") {
  // H = I: the warp is exact there (no perspective term), so the global solve lands on the identity
  // to the solver's convergence: 1e-9 in θ and τ (the cost is ~θ² times weights of order 1, and LM
  // stops once a step gains less than 100 ε (1 + cost), i.e. at θ ≲ 1e-7 … 1e-9 by Gauss–Newton's
  // quadratic convergence). The residual is rounding.
  const Ring ring = sim::complex_shape();
  PlanePoseFromMoments<double> estimator;
  REQUIRE(estimator.set_desired(desired_moments(ring)) == FeatureStatus::ok);
  const PlanePoseEstimate<double> e = estimator.estimate(desired_moments(ring));
  REQUIRE(e.status == FeatureStatus::ok);
  CHECK(e.global);
  CHECK(rotation_error(e.rotation, Pose<double>::Identity()) < 1e-9);
  CHECK(e.scaled_translation.norm() < 1e-9);
  CHECK(e.residual < 1e-20);
}

TEST_CASE("global_estimate_recovers_affine_poses_exactly_from_polygon_moments", "[plane_pose]") {
  // Rolls about the optical axis (any angle to ±180°) and translations of a few cm: the bottom row
  // of H = R + τ e3ᵀ is (0, 0, 1 + τz), so the warp between the frames is affine, the series of
  // warped_moments is exact and the polygon moments are explained exactly. The estimate must then
  // be the truth to the solver's convergence: 1e-6 rad and 1e-6 in τ (1e-6 · Z* = 0.5 µm), and the
  // residual at it rounding-level (< 1e-12, the cost of a 1e-6 error).
  const Ring ring = sim::complex_shape();
  PlanePoseFromMoments<double> estimator;
  REQUIRE(estimator.set_desired(desired_moments(ring)) == FeatureStatus::ok);
  for (double roll_deg : {-179.0, -120.0, -45.0, 0.0, 10.0, 90.0, 150.0, 180.0}) {
    for (const Eigen::Vector3d& offset : {Eigen::Vector3d(0.0, 0.0, 0.0), Eigen::Vector3d(0.03, -0.02, 0.04),
                                          Eigen::Vector3d(-0.02, 0.01, -0.05)}) {
      const Pose<double> truth = camera_displacement(0.0, 0.0, roll_deg * M_PI / 180.0, offset);
      estimator.restart();
      const PlanePoseEstimate<double> e = estimator.estimate(image_moments(truth, ring));
      INFO("roll " << roll_deg << "°, offset " << offset.transpose() << ", residual " << e.residual);
      REQUIRE(e.status == FeatureStatus::ok);
      CHECK(e.global);
      CHECK(rotation_error(e.rotation, truth) < 1e-6);
      CHECK(translation_error(e.scaled_translation, truth) < 1e-6);
      CHECK(e.residual < 1e-12);
    }
  }
}

TEST_CASE("global_estimate_recovers_tilted_poses_from_moments_the_warp_model_predicts", "[plane_pose]") {
  // The solver alone: twenty seeded poses at 30°–45° tilt, any roll, with the current moments those
  // the warp model predicts (see model_moments), so the truth has zero residual and the global
  // sweep plus LM must find it: 1e-6 rad and 1e-6 in τ, residual below 1e-12.
  for (const Ring& ring : {sim::complex_shape(), sim::l_bracket_shape()}) {
    const MomentSet<double> desired = desired_moments(ring);
    PlanePoseFromMoments<double> estimator;
    REQUIRE(estimator.set_desired(desired) == FeatureStatus::ok);
    int pose_index = 0;
    for (const Pose<double>& truth : random_displacements(20260117, 20)) {
      const MomentSet<double> current = model_moments(truth, desired, image_moments(truth, ring));
      estimator.restart();
      const PlanePoseEstimate<double> e = estimator.estimate(current);
      INFO("pose " << pose_index << " θu " << theta_u<double>(truth.linear()).transpose() << " t "
                   << truth.translation().transpose() << ": residual " << e.residual << ", "
                   << e.iterations << " iterations");
      ++pose_index;
      REQUIRE(e.status == FeatureStatus::ok);
      CHECK(e.global);
      CHECK(rotation_error(e.rotation, truth) < 1e-6);
      CHECK(translation_error(e.scaled_translation, truth) < 1e-6);
      CHECK(e.residual < 1e-12);
    }
  }
}

TEST_CASE("exact_moments_of_tilted_views_give_the_pose_within_the_series_bias_which_vanishes_at_the_goal", "[plane_pose]") {
  // With the exact moments of the projected polygon the estimate carries the truncation of
  // warped_moments' series (degree 6: three terms for order 4), whose first dropped term grows with
  // the perspective entries g, h of the homography in the centred frames, i.e. with the tilt. The
  // servo needs two things of it: a bias small enough at the start for the 2½D law to head the
  // right way (below 0.06 rad at 30°–45°: measured 1e-3 … 3.7e-2 over these twenty poses), and none
  // at the goal, where g = h = 0 and the series is exact (below 1e-7 at 0°, where the solver stops
  // after a step under 1e-6, and below 1e-4 at 1°, where the dropped term is (1/45)³ of its 45°
  // value).
  for (const Ring& ring : {sim::complex_shape(), sim::l_bracket_shape(), sim::arrow_shape()}) {
    PlanePoseFromMoments<double> estimator;
    REQUIRE(estimator.set_desired(desired_moments(ring)) == FeatureStatus::ok);
    int pose_index = 0;
    for (const Pose<double>& truth : random_displacements(20260117, 20)) {
      estimator.restart();
      const PlanePoseEstimate<double> e = estimator.estimate(image_moments(truth, ring));
      INFO("pose " << pose_index << ": residual " << e.residual << ", rotation error " << rotation_error(e.rotation, truth));
      ++pose_index;
      REQUIRE(e.status == FeatureStatus::ok);
      CHECK(rotation_error(e.rotation, truth) < 0.06);
      CHECK(translation_error(e.scaled_translation, truth) < 0.06);
    }
    for (const double tilt_deg : {1.0, 0.0}) {
      const Pose<double> truth =
          camera_displacement(tilt_deg * M_PI / 180.0, 0.7, 2.5, Eigen::Vector3d(0.01, -0.02, 0.01));
      estimator.restart();
      const PlanePoseEstimate<double> e = estimator.estimate(image_moments(truth, ring));
      INFO("tilt " << tilt_deg << "°: rotation error " << rotation_error(e.rotation, truth));
      REQUIRE(e.status == FeatureStatus::ok);
      const double tolerance = tilt_deg > 0.0 ? 1e-4 : 1e-7;
      CHECK(rotation_error(e.rotation, truth) < tolerance);
      CHECK(translation_error(e.scaled_translation, truth) < tolerance);
    }
  }
}

TEST_CASE("tracking_estimates_follow_a_sequence_of_nearby_poses_from_the_last_one", "[plane_pose]") {
  // After the first (global) image every estimate starts from the previous pose: along a path of
  // 40 steps from the identity to a 40° tilt with a 150° roll and a few cm of offset, each estimate
  // must be warm-started (global false), within the tracking budget, and the truth to 1e-6, both
  // for moments the model explains exactly (the solver) and for the exact polygon moments of an
  // affine path (rolls and translations only, where the model is exact).
  const Ring ring = sim::complex_shape();
  const MomentSet<double> desired = desired_moments(ring);
  for (const bool tilted : {true, false}) {
    PlanePoseFromMoments<double> estimator;
    REQUIRE(estimator.set_desired(desired) == FeatureStatus::ok);
    for (int step = 0; step <= 40; ++step) {
      const double s = step / 40.0;
      const Pose<double> truth = camera_displacement(tilted ? s * 40.0 * M_PI / 180.0 : 0.0, 0.6, s * 150.0 * M_PI / 180.0,
                                                     s * Eigen::Vector3d(0.02, -0.03, 0.04));
      const MomentSet<double> exact = image_moments(truth, ring);
      const PlanePoseEstimate<double> e = estimator.estimate(tilted ? model_moments(truth, desired, exact) : exact);
      INFO((tilted ? "tilted" : "affine") << " step " << step << ": residual " << e.residual << ", " << e.iterations
                                          << " iterations");
      REQUIRE(e.status == FeatureStatus::ok);
      CHECK(e.global == (step == 0));
      // The global estimate counts the iterations of all its starts; a warm start has its own budget.
      // Up to 4° of roll and 1° of tilt from one image to the next: 3 to 7 iterations measured.
      if (!e.global) CHECK(e.iterations <= 8);
      CHECK(rotation_error(e.rotation, truth) < 1e-6);
      CHECK(translation_error(e.scaled_translation, truth) < 1e-6);
    }
  }
}

TEST_CASE("warm_starts_along_a_servo_path_take_at_most_three_iterations", "[plane_pose]") {
  // A servo moves the camera by ~1/60 of the remaining displacement a period (here from 0.3, -0.2,
  // 0.6 rad and a few cm, decaying as e^(−k/60)); from the last pose, each estimate converges in
  // at most 3 iterations (measured: 2.6 on average). Those few iterations are what keep the law
  // within the control period on a Cortex-M (docs/benchmarks.md); a damping of 1e-3 at the first
  // step, as the global start uses, took 17 on this path.
  const Ring ring = sim::complex_shape();
  PlanePoseFromMoments<double> estimator;
  REQUIRE(estimator.set_desired(desired_moments(ring)) == FeatureStatus::ok);
  const Eigen::Vector3d translation(0.03, -0.02, 0.05);
  const Eigen::Vector3d rotation(0.3, -0.2, 0.6);
  for (int k = 0; k < 300; k += 1) {
    const double remaining = std::exp(-k / 60.0);
    Pose<double> desired_M_c = Pose<double>::Identity();
    desired_M_c.linear() = rotation_exp<double>(Eigen::Vector3d(remaining * rotation));
    desired_M_c.translation() = remaining * translation;
    const PlanePoseEstimate<double> e = estimator.estimate(image_moments(desired_M_c.inverse(), ring));
    INFO("image " << k << ": " << e.iterations << " iterations, residual " << e.residual);
    REQUIRE(e.status == FeatureStatus::ok);
    CHECK(e.global == (k == 0));
    if (k > 0) CHECK(e.iterations <= 3);
  }
}

TEST_CASE("restart_makes_the_next_estimate_global", "[plane_pose]") {
  const Ring ring = sim::complex_shape();
  PlanePoseFromMoments<double> estimator;
  REQUIRE(estimator.set_desired(desired_moments(ring)) == FeatureStatus::ok);
  CHECK(estimator.estimate(desired_moments(ring)).global);
  CHECK_FALSE(estimator.estimate(desired_moments(ring)).global);
  estimator.restart();
  CHECK(estimator.estimate(desired_moments(ring)).global);
}

TEST_CASE("centro_symmetric_desired_object_is_refused_as_ambiguous", "[plane_pose]") {
  // A centro-symmetric object (a 20 × 10 cm rectangle) looks the same after the point reflection
  // about its centre: the pose turned by π about the plane normal explains every moment exactly,
  // so without being told the object is symmetric the estimator cannot tell which it sees. The
  // reference is refused, with the decoupled law's criterion for oriented α (the third-order
  // signature), and no estimate is ok.
  const Ring rectangle{{-0.10, -0.05}, {0.10, -0.05}, {0.10, 0.05}, {-0.10, 0.05}};
  PlanePoseFromMoments<double> estimator;
  CHECK(estimator.set_desired(desired_moments(rectangle)) == FeatureStatus::ambiguous_orientation);
  const Pose<double> truth = camera_displacement(0.0, 0.0, 0.5, Eigen::Vector3d(0.01, 0.0, 0.0));
  CHECK(estimator.estimate(image_moments(truth, rectangle)).status != FeatureStatus::ok);
}

TEST_CASE("centro_symmetric_object_gives_the_nearer_of_the_two_poses_a_half_turn_apart", "[plane_pose]") {
  // Told the object is centro-symmetric, the estimator returns, of the two poses that explain the
  // moments — the truth and the truth turned by π about the normal through the object's centre —
  // the one with the smaller rotation: the truth for rolls within ±90°, its twin beyond. Both are
  // exact for affine views (rolls and translations, where the warp series is exact): 1e-6. The
  // rectangle is off the optical axis (its centre at (2, −1) cm) so that the twin's translation
  // differs from the truth's.
  Ring rectangle{{-0.10, -0.05}, {0.10, -0.05}, {0.10, 0.05}, {-0.10, 0.05}};
  for (Eigen::Vector2d& v : rectangle) v += Eigen::Vector2d(0.02, -0.01);
  PlanePoseFromMoments<double> estimator;
  REQUIRE(estimator.set_desired(desired_moments(rectangle), true) == FeatureStatus::ok);
  const Eigen::Vector3d centre(0.02, -0.01, kDepth);
  for (const double roll_deg : {30.0, -70.0, 120.0, -160.0}) {
    const Pose<double> truth = camera_displacement(0.0, 0.0, roll_deg * M_PI / 180.0, Eigen::Vector3d(0.01, 0.02, -0.01));
    Pose<double> half_turn = Pose<double>::Identity();
    half_turn.linear() = Eigen::Matrix3d(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ()));
    half_turn.translation() = centre - half_turn.linear() * centre;
    const Pose<double> expected = std::abs(roll_deg) < 90.0 ? truth : Pose<double>(truth * half_turn);
    estimator.restart();
    const PlanePoseEstimate<double> e = estimator.estimate(image_moments(truth, rectangle));
    INFO("roll " << roll_deg << "°: rotation error " << rotation_error(e.rotation, expected));
    REQUIRE(e.status == FeatureStatus::ok);
    CHECK(rotation_error(e.rotation, expected) < 1e-6);
    CHECK(translation_error(e.scaled_translation, expected) < 1e-6);
  }
}

TEST_CASE("non_finite_or_empty_moments_are_refused", "[plane_pose]") {
  // Garbage in: NaN or infinite moments, an empty region, moments of the other kind, or an estimate
  // before any desired image — never an ok status.
  const Ring ring = sim::complex_shape();
  const MomentSet<double> good = desired_moments(ring);
  PlanePoseFromMoments<double> estimator;
  CHECK(estimator.estimate(good).status != FeatureStatus::ok);  // no desired moments yet

  MomentSet<double> nan_desired = good;
  nan_desired.at(2, 1) = std::numeric_limits<double>::quiet_NaN();
  CHECK(estimator.set_desired(nan_desired) == FeatureStatus::non_finite_input);
  CHECK(estimator.estimate(good).status != FeatureStatus::ok);

  REQUIRE(estimator.set_desired(good) == FeatureStatus::ok);
  for (const double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                           -std::numeric_limits<double>::infinity()}) {
    for (const auto& [i, j] : {std::pair{0, 0}, std::pair{1, 0}, std::pair{2, 2}, std::pair{0, 4}, std::pair{3, 3}}) {
      MomentSet<double> m = good;
      m.at(i, j) = bad;
      INFO("m" << i << j << " = " << bad);
      CHECK(estimator.estimate(m).status == FeatureStatus::non_finite_input);
    }
  }
  MomentSet<double> empty;
  CHECK(estimator.estimate(empty).status == FeatureStatus::empty_region);
  MomentSet<double> points = good;
  points.kind = MomentKind::discrete;
  CHECK(estimator.estimate(points).status != FeatureStatus::ok);
  // The estimator still works after the refusals.
  CHECK(estimator.estimate(good).status == FeatureStatus::ok);
}

namespace {

MomentSet<float> to_float(const MomentSet<double>& m) {
  MomentSet<float> f;
  f.kind = m.kind;
  for (std::size_t k = 0; k < m.m.size(); ++k) f.m[k] = static_cast<float>(m.m[k]);
  return f;
}

const double kFloatRolls[] = {-179.0, -170.0, -155.0, -30.0, 0.0, 60.0, 155.0, 175.0, 179.0};

}  // namespace

TEST_CASE("float_estimator_accepts_affine_poses_with_small_residual", "[plane_pose][float]") {
  // S = float compiles and runs: on the exact moments of affine poses (rolls to ±179°, a few cm of
  // offset), rounded to float, every estimate is ok, global, with a residual far below the
  // 1e-2 refusal threshold (1e-6: the cost of a ~1e-3 error in weighted moment units; measured at
  // most 6e-8), and the desired image gives the identity to 1e-4 (~1000 ε_float).
  const Ring ring = sim::complex_shape();
  PlanePoseFromMoments<float> estimator;
  REQUIRE(estimator.set_desired(to_float(desired_moments(ring))) == FeatureStatus::ok);
  for (double roll_deg : kFloatRolls) {
    const Pose<double> truth = camera_displacement(0.0, 0.0, roll_deg * M_PI / 180.0, Eigen::Vector3d(0.02, -0.01, 0.03));
    estimator.restart();
    const PlanePoseEstimate<float> e = estimator.estimate(to_float(image_moments(truth, ring)));
    INFO("roll " << roll_deg << "°, residual " << e.residual);
    REQUIRE(e.status == FeatureStatus::ok);
    CHECK(e.global);
    CHECK(e.residual < 1e-6f);
  }
  estimator.restart();
  const PlanePoseEstimate<float> identity = estimator.estimate(to_float(desired_moments(ring)));
  REQUIRE(identity.status == FeatureStatus::ok);
  CHECK(rotation_error(identity.rotation.cast<double>(), Pose<double>::Identity()) < 1e-4);
  CHECK(identity.scaled_translation.cast<double>().norm() < 1e-4);
}

TEST_CASE("float_estimator_recovers_affine_poses_to_float_precision", "[plane_pose][float]") {
  // The same poses held to 1e-4 rad and 1e-4 in τ (50 µm at Z*): the float moments carry relative
  // rounding ~1e-7 and the cost floor is ~1e-12, so ~1000 ε_float is what float data supports (most
  // rolls land at 1e-7 … 1e-6 rad). Rolls such as 155°, 175°, ±179° and −170° are the ones an
  // absolute stopping rule (a gain below 100 ε, 1.2e-5 in float, above these starts' whole cost)
  // would end after one step: the rule is relative to the cost.
  const Ring ring = sim::complex_shape();
  PlanePoseFromMoments<float> estimator;
  REQUIRE(estimator.set_desired(to_float(desired_moments(ring))) == FeatureStatus::ok);
  for (double roll_deg : kFloatRolls) {
    const Pose<double> truth = camera_displacement(0.0, 0.0, roll_deg * M_PI / 180.0, Eigen::Vector3d(0.02, -0.01, 0.03));
    estimator.restart();
    const PlanePoseEstimate<float> e = estimator.estimate(to_float(image_moments(truth, ring)));
    INFO("roll " << roll_deg << "°, residual " << e.residual);
    REQUIRE(e.status == FeatureStatus::ok);
    CHECK(rotation_error(e.rotation.cast<double>(), truth) < 1e-4);
    CHECK(translation_error(e.scaled_translation.cast<double>(), truth) < 1e-4);
  }
}

TEST_CASE("plane_pose_law_centres_an_unexplained_object_by_translation_then_refuses_it", "[plane_pose][moment_servo]") {
  // Moments no pose of the desired object explains (here another object: a triangle, as a clipped
  // view is) get the centring step: a pure translation (ω = 0) that moves the centroid toward
  // its desired image point, for at most kMaxCentringSteps images in a row; then the law refuses
  // them. An explained image in between starts the count again.
  const Ring ring = sim::complex_shape();
  MomentServoSettings settings;
  settings.law = MomentLaw::plane_pose;
  MomentServo<double> servo;
  REQUIRE(servo.set_desired(desired_moments(ring), kDepth, settings) == FeatureStatus::ok);
  const Ring other{{0.02, -0.01}, {0.09, 0.00}, {0.05, 0.06}};  // centroid right of and below the desired one
  const MomentSet<double> unexplained = desired_moments(other);
  const ControlLawConfig<double> law;
  MomentServoStep<double> step = servo.step(unexplained, law);
  REQUIRE(step.ok());
  // ω = 0 up to the rounding of the SVD pseudo-inverse of [L_xyn; 0 I].
  CHECK(step.command.velocity.tail<3>().norm() < 1e-12 * step.command.velocity.head<3>().norm());
  CHECK(step.command.velocity.x() > 0.0);  // the camera moves right: the centroid's image moves left
  CHECK(servo.step(desired_moments(ring), law).ok());  // explained: the count starts again
  int accepted = 0;
  while (servo.step(unexplained, law).ok() && accepted <= 1000) ++accepted;
  CHECK(accepted == 100);
  CHECK(servo.step(unexplained, law).feature_status == FeatureStatus::unexplained_moments);
}
