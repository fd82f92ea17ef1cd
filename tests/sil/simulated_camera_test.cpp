// The simulated camera and the host's dense-moment measurement as the closed loop uses them:
// occluders of a scenario hide the object only while they are active, a lighting phase changes the
// image but not the graded moments beyond their noise, and the taught reference averages several
// images of the desired pose.
#include <string>

#include <catch2/catch.hpp>

#include "vservo/measurement/dense_moment_measurement.hpp"
#include "vservo/runner/run_loop.hpp"
#include "vservo/sil/scenario_file.hpp"
#include "vservo/sil/simulated_camera.hpp"

using namespace vservo;

namespace {

const std::string kScenarios = VSERVO_SCENARIO_DIR;

sil::Scenario noise_free_complex_object() {
  sil::Scenario s = sil::load_scenario(kScenarios + "/paper_2_2_1_complex_object.yaml");
  s.noise_sigma = 0.0;
  return s;
}

measurement::DenseMomentMeasurement dense_of(const sil::Scenario& s) {
  return measurement::DenseMomentMeasurement(s.tracker_camera, s.binarization);
}

}  // namespace

TEST_CASE("an_occluder_hides_the_object_only_while_it_is_active") {
  sil::Scenario s = noise_free_complex_object();
  sil::OccluderSpec board;
  board.centre = Eigen::Vector3d(0.05, 0.0, 0.1);  // 10 cm in front of the object plane
  board.width = 0.08;
  board.height_extent = 0.3;
  board.from_iteration = 10;
  board.to_iteration = 20;
  s.occluders.push_back(board);
  sil::SimulatedCamera camera(s, {});
  measurement::DenseMomentMeasurement dense = dense_of(s);
  const source::Frame before = camera.frame_at(s.desired_pose, 9);
  const source::Frame during = camera.frame_at(s.desired_pose, 15);
  const source::Frame after = camera.frame_at(s.desired_pose, 21);
  CHECK(*before.visible_fraction == Approx(1.0).margin(1e-9));
  CHECK(*after.visible_fraction == Approx(1.0).margin(1e-9));
  // An 8 cm wide board over a 21 cm object near its middle hides a good part of it.
  CHECK(*during.visible_fraction < 0.8);
  CHECK(*during.visible_fraction > 0.2);
  CHECK(dense.measure(during).moments(0, 0) < 0.9 * dense.measure(before).moments(0, 0));
}

TEST_CASE("graded_moments_follow_the_object_not_the_lighting") {
  sil::Scenario s = noise_free_complex_object();
  s.lighting = {sil::LightingPhase{0, 1.0, 0.0}, sil::LightingPhase{5, 0.6, 30.0}};
  sil::SimulatedCamera camera(s, {});
  measurement::DenseMomentMeasurement dense = dense_of(s);
  const source::Frame bright_frame = camera.frame_at(s.desired_pose, 0);
  const source::Frame dim_frame = camera.frame_at(s.desired_pose, 5);
  const measurement::Observation bright = dense.measure(bright_frame);
  const measurement::Observation dim = dense.measure(dim_frame);
  CHECK(bright_frame.image(240, 320) != dim_frame.image(240, 320));  // the lighting changed the image
  // Graded levels follow the two classes, so the area moves only by the 8-bit rounding of the
  // boundary pixels' weights (≤ ½ level of ~110 per pixel over ~800 boundary pixels of ~18 000).
  CHECK(dim.moments(0, 0) == Approx(bright.moments(0, 0)).epsilon(1e-3));
  CHECK(dim.moments(1, 0) / dim.moments(0, 0) == Approx(bright.moments(1, 0) / bright.moments(0, 0)).margin(1e-5));
}

TEST_CASE("the_taught_reference_averages_its_images") {
  sil::Scenario s = sil::load_scenario(kScenarios + "/paper_2_2_1_complex_object.yaml");  // noise 2
  sil::SimulatedCamera camera(s, {});
  measurement::DenseMomentMeasurement dense = dense_of(s);
  const measurement::Observation one = dense.measure(camera.frame_at(s.desired_pose, -1));
  const measurement::Observation two = dense.measure(camera.frame_at(s.desired_pose, -2));
  sil::DesiredImages desired(camera, s.desired_pose);
  const runner::TaughtReference mean = runner::teach_desired(dense, desired, 2);
  for (std::size_t k = 0; k < mean.observation.moments.m.size(); ++k) {
    CHECK(mean.observation.moments.m[k] == Approx(0.5 * (one.moments.m[k] + two.moments.m[k])).epsilon(1e-12));
  }
  CHECK(one.moments(0, 0) != two.moments(0, 0));  // each image has its own noise
  CHECK(*mean.min_visible_fraction == Approx(1.0).margin(1e-9));
}

TEST_CASE("the_simulated_camera_follows_its_pose_provider_and_counts_iterations") {
  sil::Scenario s = noise_free_complex_object();
  Pose<double> where = s.initial_pose;
  sil::SimulatedCamera camera(s, [&where] { return where; });
  source::Frame first;
  REQUIRE(camera.next(first));
  where = s.desired_pose;
  source::Frame second;
  REQUIRE(camera.next(second));
  CHECK(first.index == 0);
  CHECK(second.index == 1);
  CHECK((first.true_cMo->translation() - s.initial_pose.translation()).norm() == Approx(0.0).margin(1e-12));
  CHECK((second.true_cMo->translation() - s.desired_pose.translation()).norm() == Approx(0.0).margin(1e-12));
  // The image is the one frame_at gives for that pose and iteration (noise-free here).
  CHECK(cv::norm(second.image, camera.frame_at(s.desired_pose, 1).image, cv::NORM_INF) == 0.0);
}
