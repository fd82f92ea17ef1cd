// The feature path from the wire's normalised moments (core/normalised_features.hpp) against the
// raw-moment path, over the poses of float_pipeline_test and fixed_core_test: in double the two are
// the same function (≤ 1e-9 of each feature's and row's size, every invariant, dense and points,
// the true and the desired plane); in Q15.16 (fixed::Fixed<16>), decoded from the sample's integer
// codes, against the same path in double on the same codes, within the bounds stated (and measured)
// below and in docs/math.md, "The feature path in fixed point".
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "planar_scene.hpp"
#include "vservo/fixed/fixed_point.hpp"
#include "vservo/core/exact_invariant_row.hpp"
#include "vservo/core/invariant_selection.hpp"
#include "vservo/core/moment_servo.hpp"
#include "vservo/core/normalised_features.hpp"
#include "vservo/protocol/normalised_moment_codec.hpp"

using namespace vservo;

// The measured figures, printed on the host (the target's newlib-nano formats no floating point:
// there the assertions alone run).
#if defined(__arm__)
template <typename... A>
void ignore_report(const A&... /*a*/) {}
#define REPORT(...) ignore_report(__VA_ARGS__)
#else
#define REPORT(...) std::printf(__VA_ARGS__)
#endif

namespace {

using Q16 = fixed::Fixed<16>;

struct Scene {
  const char* name;
  MomentSet<double> desired, current;
  Plane<double> plane;
  ObjectSymmetry symmetry;
};

std::vector<Scene> scenes() {
  std::vector<Scene> out;
  const auto shape = test::complex_shape();
  for (const auto& cMo : {test::camera_pose(0.6, Eigen::Vector3d(0.3, -0.2, 0.7), 0.05, -0.03),
                          test::camera_pose(0.8, Eigen::Vector3d(-0.5, 0.3, 2.0), -0.08, 0.06)}) {
    out.push_back({"complex shape", test::image_polygon_moments(test::camera_pose(0.5), shape),
                   test::image_polygon_moments(cMo, shape), test::object_plane(cMo), ObjectSymmetry::non_symmetric});
    out.push_back({"rectangle", test::image_polygon_moments(test::camera_pose(0.5), test::rectangle(0.08, 0.04)),
                   test::image_polygon_moments(cMo, test::rectangle(0.08, 0.04)), test::object_plane(cMo),
                   ObjectSymmetry::centro_symmetric});
  }
  std::mt19937 rng(67);
  const auto points = test::random_points(rng, 30, 0.1);
  const auto cMo = test::camera_pose(0.6, Eigen::Vector3d(0.3, -0.2, 0.7), 0.05, -0.03);
  out.push_back({"30 points", test::image_point_moments(test::camera_pose(0.5), points),
                 test::image_point_moments(cMo, points), test::object_plane(cMo), ObjectSymmetry::non_symmetric});
  return out;
}

NormalisedMoments<double> normalised(const MomentSet<double>& m) {
  NormalisedMoments<double> n;
  REQUIRE(normalise_moments(m, n));
  return n;
}

// The sample's frames as the controller's assembler keeps them.
std::array<protocol::Payload, protocol::kMaxFramesPerMessage> wire_payloads(const MomentSet<double>& m) {
  const protocol::EncodedSample sample = protocol::encode_moments(protocol::message(protocol::kMomentSample), m, 0);
  REQUIRE(sample.status == protocol::FrameStatus::ok);
  std::array<protocol::Payload, protocol::kMaxFramesPerMessage> payloads{};
  for (std::uint8_t k = 0; k < sample.frame_count; ++k) payloads[k] = sample.frames[k].data;
  return payloads;
}

template <typename S>
NormalisedMoments<S> from_wire(const MomentSet<double>& m) {
  const auto payloads = wire_payloads(m);
  NormalisedMoments<S> n;
  REQUIRE(protocol::normalised_moments_from_frames(protocol::message(protocol::kMomentSample), payloads.data(), n));
  return n;
}

template <typename S>
Plane<S> plane_of(const Plane<double>& p) {
  return {S(p.a), S(p.b), S(p.c)};
}

// Every invariant, in pairs (c1, c2), (c2, c3), …, (py, c1).
std::vector<FeatureConfig> every_invariant(const Scene& scene) {
  std::vector<FeatureConfig> configs;
  const AlphaMode alpha = FeatureConfig::for_object(scene.symmetry).alpha;
  for (int k = 0; k < kInvariantCount; ++k) {
    configs.push_back({static_cast<Invariant>(k), static_cast<Invariant>((k + 1) % kInvariantCount), alpha});
  }
  return configs;
}

double row_scale(const FeatureSample<double>& d, int k) {
  return std::max({std::abs(d.s(k)), d.interaction.row(k).cwiseAbs().maxCoeff(), 1e-3});
}

}  // namespace

TEST_CASE("normalised_features_equal_raw_moment_features_in_double", "[normalised]") {
  double worst = 0;
  for (const Scene& scene : scenes()) {
    for (const FeatureConfig& config : every_invariant(scene)) {
      const auto raw_ref = make_feature_reference(scene.desired, 0.5, config);
      const auto norm_ref = make_feature_reference(normalised(scene.desired), 0.5, config);
      REQUIRE(raw_ref.status == norm_ref.status);
      if (raw_ref.status != FeatureStatus::ok) continue;
      for (const Plane<double>& plane : {scene.plane, Plane<double>::fronto_parallel(0.5)}) {
        for (const MomentSet<double>* m : {&scene.current, &scene.desired}) {
          const auto raw = compute_features_and_interaction(*m, plane, config, raw_ref.reference);
          const auto norm = compute_features_and_interaction(normalised(*m), plane, config, norm_ref.reference);
          REQUIRE(raw.status == norm.status);
          if (raw.status != FeatureStatus::ok) continue;
          for (int k = 0; k < kFeatureCount; ++k) {
            const double scale = row_scale(raw, k);
            const double ds = std::abs(norm.s(k) - raw.s(k)) / scale;
            const double dl = (norm.interaction.row(k) - raw.interaction.row(k)).cwiseAbs().maxCoeff() / scale;
            worst = std::max({worst, ds, dl});
            INFO(scene.name << " " << invariant_name(config.first) << "," << invariant_name(config.second)
                            << " feature " << k);
            CHECK(ds <= 1e-9);
            CHECK(dl <= 1e-9);
          }
          const auto values = compute_features(normalised(*m), config, norm_ref.reference);
          REQUIRE(values.status == FeatureStatus::ok);
          // The values alone and the values of the Jets are the same operations; a build that
          // contracts multiply-adds into FMAs (the Cortex-M7's) may fuse them differently in the
          // two, which moves the last bits only: 1e-12 of the features' size.
          CHECK((values.s - norm.s).cwiseAbs().maxCoeff() <= 1e-12 * std::max(1.0, norm.s.cwiseAbs().maxCoeff()));
        }
      }
    }
  }
  REPORT("normalised vs raw path in double: worst %.3g of the size\n", worst);
}

// Q15.16 from the wire's codes against double from the same codes: the error of the fixed-point
// arithmetic alone (the wire's own quantisation is moment_codec_test's).
TEST_CASE("normalised_features_in_q15_16_match_double", "[normalised][fixed]") {
  const auto plane_star = Plane<double>::fronto_parallel(0.5);
  double worst_feature = 0;
  double worst_row = 0;
  for (const Scene& scene : scenes()) {
    const auto choice = select_invariants(normalised(scene.desired), plane_star, 0.5, scene.symmetry);
    REQUIRE(choice.status == FeatureStatus::ok);
    const auto ref_d = make_feature_reference(from_wire<double>(scene.desired), 0.5, choice.config);
    fixed::clear_saturation();
    const auto ref_q = make_feature_reference(from_wire<Q16>(scene.desired), Q16(0.5), choice.config);
    REQUIRE(ref_q.status == FeatureStatus::ok);
    for (const auto& [m, plane] : {std::pair{&scene.current, scene.plane}, std::pair{&scene.desired, plane_star}}) {
      const auto d = compute_features_and_interaction(from_wire<double>(*m), plane, choice.config, ref_d.reference);
      const auto q = compute_features_and_interaction(from_wire<Q16>(*m), plane_of<Q16>(plane), choice.config,
                                                      ref_q.reference);
      REQUIRE(d.status == FeatureStatus::ok);
      REQUIRE(q.status == FeatureStatus::ok);
      for (int k = 0; k < kFeatureCount; ++k) {
        const double scale = row_scale(d, k);
        const double ds = std::abs(q.s(k).to_double() - d.s(k)) / scale;
        const double dl = (q.interaction.row(k).cast<double>() - d.interaction.row(k)).cwiseAbs().maxCoeff() / scale;
        REPORT("%s %s,%s feature %d: |s| %.3g |L| %.3g  ds %.3g  dL %.3g (of the size)\n", scene.name,
                    invariant_name(choice.config.first), invariant_name(choice.config.second), k, std::abs(d.s(k)),
                    d.interaction.row(k).cwiseAbs().maxCoeff(), ds, dl);
        worst_feature = std::max(worst_feature, ds);
        worst_row = std::max(worst_row, dl);
        // xn, yn, an, α: a few ulp of Q15.16 (measured ≤ 1.6e-5 and 7.1e-5 of the size). The
        // invariants: ratios of products of up to four η, each order first scaled towards unit size
        // (moment_features.hpp); measured ≤ 3.1e-4 (values) and 3.8e-3 (rows) of the size.
        const bool invariant = k == kR1 || k == kR2;
        CHECK(ds <= (invariant ? 1e-3 : 1e-4));
        CHECK(dl <= (invariant ? 1e-2 : 2e-4));
      }
    }
    CHECK(fixed::saturation_count() == 0);
  }
  REPORT("Q15.16 vs double: worst feature %.3g, worst row %.3g of the size\n", worst_feature, worst_row);
}

namespace {

struct LoopResult {
  int steps = 0;            // servo steps run (all ok)
  double error_norm = 0;    // ‖s − s*‖ at the end
  double translation = 0;   // m, from the desired pose, at the end
  double rotation = 0;      // rad
  double settled_translation = 0;  // the largest over the settled periods (run_loop's settle_from on)
  double settled_rotation = 0;
};

// The moment servo of the decoupled law in closed loop on exact image moments: each period the
// object's moments go through the wire's frames, are decoded into S from their codes, and the
// twist moves the camera for dt (test::move_camera). Saturations are cleared before each step, as
// the controller does.
// The servo's task: an object, where the camera starts, and the invariants (c6, c7, or the
// controller's automatic choice).
struct LoopTask {
  std::vector<Eigen::Vector2d> shape = test::complex_shape();
  Pose<double> start = test::camera_pose(0.56, {0.12, -0.1, 0.35}, 0.03, -0.02);
  bool automatic_invariants = false;
};

template <typename S>
LoopResult run_loop(InteractionModel model, int periods, int settle_from = 0, const LoopTask& task = {}) {
  const auto& shape = task.shape;
  const Pose<double> desired = test::camera_pose(0.5);
  Pose<double> cMo = task.start;
  MomentServoSettings settings;
  settings.automatic_invariants = task.automatic_invariants;
  settings.first = Invariant::c6;
  settings.second = Invariant::c7;
  settings.model = model;
  MomentServo<S> servo;
  fixed::clear_saturation();
  REQUIRE(servo.set_desired(from_wire<S>(test::image_polygon_moments(desired, shape)), S(0.5), settings) ==
          FeatureStatus::ok);
  ControlLawConfig<S> law;
  law.gain = {S(1.0), S(1.0), S(1.0)};
  const double dt = 0.02;
  LoopResult out;
  for (int k = 0; k < periods; ++k) {
    fixed::clear_saturation();
    const MomentServoStep<S> step = servo.step(from_wire<S>(test::image_polygon_moments(cMo, shape)), law);
    INFO((std::numeric_limits<S>::is_exact ? "fixed" : "floating") << " step " << k << ": "
                                                                  << to_string(step.feature_status) << ", "
                                                                  << to_string(step.command.status));
    REQUIRE(step.ok());
    ++out.steps;
    out.error_norm = static_cast<double>(step.error_norm);
    cMo = test::move_camera(cMo, step.command.velocity.template cast<double>() * dt);
    const Pose<double> error = desired * cMo.inverse();
    out.translation = error.translation().norm();
    out.rotation = Eigen::AngleAxisd(error.rotation()).angle();
    if (k >= settle_from) {
      out.settled_translation = std::max(out.settled_translation, out.translation);
      out.settled_rotation = std::max(out.settled_rotation, out.rotation);
    }
  }
  return out;
}

}  // namespace

// The fixed-point servo converges where the double one does, from the controller bench's start
// (12 cm, 22° with tilt), with L̂ = L* and L̂ = L, and settles as close. With gain 1 and a 20 ms
// period the transient is e^(−0.02 k): after 1200 periods (e^(−24) of the start) every servo is at
// its floor, and the largest error over periods 1200 … 1600 is that floor's band. Double's is set
// by the wire's codes (22 fraction bits on each η); in Q11.20 the η keep 20 of them and the
// invariants' values are exact (exact_invariant.hpp), so the band is within twice double's; in
// Q15.16 (16 bits) the loop dithers about a millimetre and a tenth of a degree from the pose.
// Measured figures in docs/math.md; all printed.
TEST_CASE("fixed_moment_servo_settles_within_twice_double_in_closed_loop_from_the_wire", "[normalised][fixed]") {
  constexpr int kPeriods = 1600;
  constexpr int kSettled = 1200;
  for (InteractionModel model : {InteractionModel::desired, InteractionModel::current}) {
    const LoopResult d = run_loop<double>(model, kPeriods, kSettled);
    const LoopResult q16 = run_loop<Q16>(model, kPeriods, kSettled);
    const LoopResult q20 = run_loop<fixed::Fixed<20>>(model, kPeriods, kSettled);
    REPORT("settled band, L̂ %s: double %.3g mm, %.3g deg; Q15.16 %.3g mm, %.3g deg; Q11.20 %.3g mm, %.3g deg\n",
           to_string(model), 1e3 * d.settled_translation, d.settled_rotation * 180 / M_PI,
           1e3 * q16.settled_translation, q16.settled_rotation * 180 / M_PI, 1e3 * q20.settled_translation,
           q20.settled_rotation * 180 / M_PI);
    CHECK(d.settled_translation < 2e-5);
    CHECK(q16.settled_translation < 2.5e-3);
    CHECK(q16.settled_rotation < 0.25 * M_PI / 180);
    CHECK(q20.settled_translation < 2 * d.settled_translation);
    CHECK(q20.settled_rotation < 2 * d.settled_rotation);
  }
}

// On tasks nobody tuned: eight random star-shaped polygons (8 vertices within 6–9 cm), each from a
// random start (depth 0.45–0.6 m, tilt uniform in direction and up to 20°, image-plane offset up
// to 4 cm), the invariants chosen automatically as the controller does (std::mt19937 seeded
// 20261224; every draw printed). Both scalars choose the same pair, and where the shape allows an
// oriented α both settle, L̂ = L*, within 0.1 mm and 0.01°, below the least final error that the
// shipped moment scenarios' measurements leave (0.17 mm, docs/math.md). Not within twice
// double's band, as on the complex shape above: Q11.20's floor is its own resolution's, double's
// the wire's, and double's is as small as 0.002 mm on some shapes (measured 0.2–7× it, printed).
// On the host only: the target runs the fixed case above.
#if !defined(__arm__)
TEST_CASE("fixed_moment_servo_settles_on_random_shapes_and_starts_as_double_does", "[normalised][fixed]") {
  constexpr double kSettledMetres = 1e-4;
  constexpr double kSettledRadians = 0.01 * M_PI / 180;
  std::mt19937 random(20261224);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> gaussian(0.0, 1.0);
  int servoed = 0;
  for (int draw = 0; draw < 8; ++draw) {
    LoopTask task;
    task.shape = test::random_polygon(random, 8, 0.06 + 0.03 * unit(random));
    Eigen::Vector3d axis(gaussian(random), gaussian(random), gaussian(random));
    axis.normalize();
    const double tilt = 20.0 * M_PI / 180 * unit(random);
    task.start = test::camera_pose(0.45 + 0.15 * unit(random), tilt * axis, 0.04 * (2 * unit(random) - 1),
                                   0.04 * (2 * unit(random) - 1));
    task.automatic_invariants = true;
    INFO("random task " << draw);
    // A shape too symmetric for the oriented α is refused by both alike: nothing to servo.
    const auto wire = test::image_polygon_moments(test::camera_pose(0.5), task.shape);
    const auto choice_d = select_invariants(from_wire<double>(wire), Plane<double>::fronto_parallel(0.5), 0.5,
                                            ObjectSymmetry::non_symmetric);
    const auto choice_q = select_invariants(from_wire<fixed::Fixed<20>>(wire), plane_of<fixed::Fixed<20>>(Plane<double>::fronto_parallel(0.5)),
                                            fixed::Fixed<20>(0.5), ObjectSymmetry::non_symmetric);
    CHECK(choice_q.status == choice_d.status);
    if (choice_d.status != FeatureStatus::ok) {
      REPORT("random task %d: refused by both, %s\n", draw, to_string(choice_d.status));
      continue;
    }
    // The same pair: a saturated candidate is not chosen (invariant_selection.hpp).
    CHECK(choice_q.config.first == choice_d.config.first);
    CHECK(choice_q.config.second == choice_d.config.second);
    const LoopResult d = run_loop<double>(InteractionModel::desired, 1600, 1200, task);
    const LoopResult q20 = run_loop<fixed::Fixed<20>>(InteractionModel::desired, 1600, 1200, task);
    REPORT("random task %d (tilt %.1f deg): settled band double %.3g mm, %.3g deg; Q11.20 %.3g mm, %.3g deg\n", draw,
           tilt * 180 / M_PI, 1e3 * d.settled_translation, d.settled_rotation * 180 / M_PI,
           1e3 * q20.settled_translation, q20.settled_rotation * 180 / M_PI);
    ++servoed;
    CHECK(d.settled_translation < kSettledMetres);
    CHECK(d.settled_rotation < kSettledRadians);
    CHECK(q20.settled_translation < kSettledMetres);
    CHECK(q20.settled_rotation < kSettledRadians);
  }
  CHECK(servoed >= 6);
}
#endif  // !defined(__arm__)

namespace {

using Q20 = fixed::Fixed<20>;

// The DesiredMoments sample of scenarios/paper_2_3_points_ssd.yaml as the controller receives it
// (its 16 frames' payloads): the desired image's 30 Harris corners tracked by integer SSD, a noisy
// point set whose c3 numerator is 1/30 of its denominator.
constexpr std::uint8_t kSsdDesiredFrames[16][8] = {
    {24, 0, 1, 0, 0, 0, 96, 1},          {165, 16, 241, 207, 0, 227, 184, 255}, {32, 32, 10, 51, 101, 5, 0, 0},
    {82, 48, 245, 13, 3, 55, 204, 237},  {19, 64, 209, 50, 251, 99, 134, 0},    {142, 80, 130, 244, 1, 113, 196, 30},
    {16, 96, 28, 26, 5, 108, 172, 5},    {53, 112, 143, 167, 255, 156, 117, 7}, {142, 128, 33, 154, 226, 199, 96, 249},
    {67, 144, 224, 60, 255, 71, 101, 0}, {225, 160, 44, 104, 0, 185, 69, 1},    {228, 176, 177, 242, 31, 168, 156, 5},
    {46, 192, 14, 237, 2, 137, 154, 0},  {91, 208, 50, 141, 1, 224, 114, 255},  {55, 224, 220, 240, 2, 218, 5, 41},
    {128, 240, 0, 0, 134, 48, 246, 60}};

template <typename S>
NormalisedMoments<S> ssd_desired_moments() {
  std::array<protocol::Payload, protocol::kMaxFramesPerMessage> payloads{};
  for (std::size_t f = 0; f < 16; ++f) {
    for (std::size_t b = 0; b < 8; ++b) payloads[f][b] = kSsdDesiredFrames[f][b];
  }
  NormalisedMoments<S> n;
  REQUIRE(protocol::normalised_moments_from_frames(protocol::message(protocol::kDesiredMoments), payloads.data(), n));
  return n;
}

}  // namespace

// On the host only: the target images' test runner does not honour should-fail.
#if !defined(__arm__)
// Q11.20 against double on the same codes, at the desired pose of the SSD point set: the pair the
// controller selects (c3, c9), their values and their L* rows. c3 = I5/I6 cancels: I5 = (|A|⁴ −
// 3|B|⁴ − 6|A|²|B|² + 8 Re(A B̄³))/64 with A = μ30 − 3μ12 + i(3μ21 − μ03), B = μ30 + μ12 + i(μ21 +
// μ03) is 9.95e-6 in the unit frame against terms of 1.2e-3; order 3 scaled by 2 (moment_features.hpp)
// makes I5 168 ulp of Q11.20. In Fixed arithmetic the ½ ulp rounding of each of its ~12 products
// leaves c3 5.7e-3 of itself off (0.0334 against 0.0332); the value comes from the exact
// polynomials instead (exact_invariant.hpp): what is left is the decode's ½ ulp on each η (Q11.20
// keeps 20 of the wire's 22 fraction bits), Σ|∂c3/∂η| · 2⁻²¹ ≤ 5e-4 of c3 at most, measured 5.5e-5,
// within 1e-4. c9 (order 5, sums of squares, no cancellation) within 1e-4 too. The L* rows the
// servo uses are exact in the same way (exact_invariant_row.hpp): both 1.5e-5 of their size off,
// within the values' 1e-4. The Jets' rounded rows, which every step's L uses, leave c3's 5.2e-3 of
// its size off: pinned as should-fail below.
template <typename Check>
void compare_ssd_pair(Check check, bool exact_rows = true) {
  const auto d = ssd_desired_moments<double>();
  const auto q = ssd_desired_moments<Q20>();
  const auto plane_d = Plane<double>::fronto_parallel(0.5);
  const auto plane_q = Plane<Q20>::fronto_parallel(Q20(0.5));
  const auto choice_d = select_invariants(d, plane_d, 0.5, ObjectSymmetry::non_symmetric);
  const auto choice_q = select_invariants(q, plane_q, Q20(0.5), ObjectSymmetry::non_symmetric);
  REQUIRE(choice_d.status == FeatureStatus::ok);
  REQUIRE(choice_q.status == FeatureStatus::ok);
  CHECK(choice_d.config.first == Invariant::c3);
  CHECK(choice_d.config.second == Invariant::c9);
  CHECK(choice_q.config.first == choice_d.config.first);
  CHECK(choice_q.config.second == choice_d.config.second);

  const auto ref_d = make_feature_reference(d, 0.5, choice_d.config);
  fixed::clear_saturation();
  const auto ref_q = make_feature_reference(q, Q20(0.5), choice_d.config);
  const auto star_d = compute_features_and_interaction(d, plane_d, choice_d.config, ref_d.reference);
  auto star_q = compute_features_and_interaction(q, plane_q, choice_d.config, ref_q.reference);
  if (exact_rows) take_exact_invariant_rows(normalised_moment_jets(q, plane_q), choice_d.config, star_q);
  REQUIRE(star_d.status == FeatureStatus::ok);
  REQUIRE(star_q.status == FeatureStatus::ok);
  CHECK(fixed::saturation_count() == 0);
  for (int k : {kR1, kR2}) {
    const double size = std::abs(star_d.s(k));
    const double row_size = star_d.interaction.row(k).cwiseAbs().maxCoeff();
    const double ds = std::abs(star_q.s(k).to_double() - star_d.s(k)) / size;
    const double dl = (star_q.interaction.row(k).cast<double>() - star_d.interaction.row(k)).cwiseAbs().maxCoeff() /
                      row_size;
    REPORT("ssd %s: double %.9g, Q11.20 %.9g: ds %.3g, dL %.3g (of the size)\n",
           invariant_name(k == kR1 ? choice_d.config.first : choice_d.config.second), star_d.s(k),
           star_q.s(k).to_double(), ds, dl);
    check(ds, dl);
  }
}

TEST_CASE("q11_20_c3_and_c9_of_the_ssd_point_set_match_double", "[normalised][fixed]") {
  compare_ssd_pair([](double ds, double) { CHECK(ds <= 1e-4); });
}

TEST_CASE("q11_20_exact_rows_of_c3_and_c9_of_the_ssd_point_set_match_double", "[normalised][fixed]") {
  compare_ssd_pair([](double, double dl) { CHECK(dl <= 1e-4); });
}

TEST_CASE("q11_20_rounded_rows_of_c3_and_c9_of_the_ssd_point_set_match_double", "[normalised][fixed][!shouldfail]") {
  compare_ssd_pair([](double, double dl) { CHECK(dl <= 1e-3); }, false);
}
#endif  // !defined(__arm__)

// The motion field's support masks (normalised_moment_interaction.hpp), which the fixed-point rows
// sum over, against the field itself on random planes and frames in double: every coefficient
// outside its mask is exactly zero, and every one inside is non-zero on some draw (a mask neither
// too small nor too large).
TEST_CASE("the_scaled_motion_field_is_zero_exactly_outside_its_declared_support", "[normalised]") {
  std::mt19937 rng(29);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uint8_t seen_u[6] = {}, seen_v[6] = {};
  for (int trial = 0; trial < 50; ++trial) {
    NormalisedMoments<double> n;
    n.xg = 0.3 * u(rng);
    n.yg = 0.3 * u(rng);
    n.r = 0.05 + 0.1 * std::abs(u(rng));
    n.inverse_r = 1.0 / n.r;
    const Plane<double> plane{0.5 * u(rng), 0.5 * u(rng), 2.0 + u(rng)};
    const detail::ScaledMotionField<double> f = detail::scaled_motion_field(n, plane);
    for (std::size_t t = 0; t < 6; ++t) {
      for (int k = 0; k < 6; ++k) {
        const auto bit = static_cast<std::uint8_t>(1U << static_cast<unsigned>(k));
        INFO("monomial " << t << ", component " << k);
        if ((detail::kFieldSupportU[t] & bit) == 0) CHECK(f.u[t](k) == 0.0);
        if ((detail::kFieldSupportV[t] & bit) == 0) CHECK(f.v[t](k) == 0.0);
        if (f.u[t](k) != 0.0) seen_u[t] = static_cast<std::uint8_t>(seen_u[t] | bit);
        if (f.v[t](k) != 0.0) seen_v[t] = static_cast<std::uint8_t>(seen_v[t] | bit);
      }
    }
  }
  for (std::size_t t = 0; t < 6; ++t) {
    CHECK(seen_u[t] == detail::kFieldSupportU[t]);
    CHECK(seen_v[t] == detail::kFieldSupportV[t]);
  }
}

// The fixed-point rows as straight-line code (the cores with a 64-bit multiply) and as loops (the
// Cortex-M0+'s, kernel.hpp): the same exact sums, so the same rows bit for bit, on the test scenes
// at their current planes, dense and point objects alike.
TEST_CASE("the_unrolled_and_looped_fixed_point_moment_rows_agree_bit_for_bit", "[normalised][fixed]") {
  using Q20 = fixed::Fixed<20>;
  int rows = 0;
  for (const Scene& scene : scenes()) {
    const NormalisedMoments<Q20> n = from_wire<Q20>(scene.current);
    const Plane<Q20> plane{Q20(scene.plane.a), Q20(scene.plane.b), Q20(scene.plane.c)};
    fixed::clear_saturation();
    const MomentArray<Jet<Q20, 6>> unrolled = normalised_moment_jets<Q20, true>(n, plane);
    const MomentArray<Jet<Q20, 6>> looped = normalised_moment_jets<Q20, false>(n, plane);
    CHECK(fixed::saturation_count() == 0);
    for (std::size_t m = 0; m < unrolled.size(); ++m) {
      bool moving = false;
      for (int k = 0; k < 6; ++k) {
        CHECK(unrolled[m].v(k) == looped[m].v(k));
        moving = moving || !(unrolled[m].v(k) == Q20(0));
      }
      if (moving) ++rows;
    }
  }
  CHECK(rows > 0);
}
