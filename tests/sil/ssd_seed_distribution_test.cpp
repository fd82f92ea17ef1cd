// The SSD point set's closed loop (scenarios/paper_2_3_points_ssd.yaml) over the run seeds 1 … 36
// in double, float and the fixed-point format of cores without an FPU: its integer block matcher
// snaps each point to whole pixels, so the final error at one seed is a draw (float, whose
// rounding is its only difference from double, ends 5.8×, 6.6× and 5.7× double's at seeds 6, 8 and
// 35), and the scalars are compared by their distributions (docs/math.md, "The controller in fixed
// point"). Thirty-six seeds, because the worst of twelve is itself a draw: over seeds 1 … 12
// double's worst was 6.5 mm, over 1 … 36 it is 10.4 mm (seed 25), and float's 14.4 mm (seed 35).
// 108 closed-loop runs: label basin, with the other distributions over draws, out of the sanitizer
// build, where fixed_point_closed_loop_test runs the same code at the shipped seed.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "vservo/sil/closed_loop.hpp"
#include "vservo/sil/scenario_file.hpp"

using namespace vservo;

namespace {

runner::RunSummary run_at_seed(sil::ControllerScalar scalar, std::uint64_t seed) {
  sil::Scenario scenario = sil::load_scenario(std::string(VSERVO_SCENARIO_DIR) + "/paper_2_3_points_ssd.yaml");
  scenario.controller_scalar = scalar;
  scenario.seed = seed;
  sil::ClosedLoop loop(scenario);
  loop.run();
  return loop.summary();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct FinalErrors {
  std::vector<double> mm, deg;
};

}  // namespace

// Over the run seeds 1 … 36 (the image noise and the tracker's draws), every run converges in each
// scalar, and the median and the worst final error of the fixed-point and of the float controller
// are within twice double's, translation and rotation (docs/math.md, "The controller in fixed point": the
// per-seed table it prints).
TEST_CASE("fixed_point_and_float_controllers_within_twice_double_over_the_ssd_point_sets_seeds") {
  constexpr std::uint64_t kSeeds = 36;
  const sil::ControllerScalar scalars[] = {sil::ControllerScalar::double_precision, sil::ControllerScalar::single_precision,
                                           sil::ControllerScalar::fixed_point};
  FinalErrors errors[3];
  for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
    std::printf("ssd seed %2llu:", static_cast<unsigned long long>(seed));
    for (int k = 0; k < 3; ++k) {
      const runner::RunSummary r = run_at_seed(scalars[k], seed);
      INFO("seed " << seed << ", scalar " << k << ": " << r.stop_reason << " after " << r.iterations);
      CHECK(r.converged);
      errors[k].mm.push_back(r.final_translation_error_mm);
      errors[k].deg.push_back(r.final_rotation_error_deg);
      std::printf("  %s %6.3f mm %6.4f deg (%d)", k == 0 ? "double" : k == 1 ? "float" : "fixed",
                  r.final_translation_error_mm, r.final_rotation_error_deg, r.iterations);
    }
    std::printf("\n");
  }
  std::printf("ssd medians: double %.3f mm %.4f deg, float %.3f mm %.4f deg, fixed %.3f mm %.4f deg\n",
              median(errors[0].mm), median(errors[0].deg), median(errors[1].mm), median(errors[1].deg),
              median(errors[2].mm), median(errors[2].deg));
  const auto worst = [](const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); };
  for (int k = 1; k < 3; ++k) {
    INFO("scalar " << k);
    CHECK(median(errors[k].mm) <= 2.0 * median(errors[0].mm));
    CHECK(median(errors[k].deg) <= 2.0 * median(errors[0].deg));
    CHECK(worst(errors[k].mm) <= 2.0 * worst(errors[0].mm));
    CHECK(worst(errors[k].deg) <= 2.0 * worst(errors[0].deg));
  }
}
