// vs-arm-bench: the simulated arm's cost (docs/benchmarks.md, "The simulated arm"), one JSON object
// a line: {"name": …, "median": …, "unit": "us"}, the median over samples of the per-call time.
// --quick: fewer samples.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <functional>
#include <vector>

#include "vservo/hal/simulated_arm.hpp"

namespace {

using namespace vservo;
using namespace vservo::hal;
using Clock = std::chrono::steady_clock;

int g_samples = 41;

template <typename T>
void keep(const T& value) {
  asm volatile("" : : "g"(&value) : "memory");  // the result is used: the work is not optimised away
}

// Median per-call time in microseconds, each sample at least 2 ms long.
double median_us(const std::function<void()>& call) {
  int calls = 1;
  for (;;) {
    const auto t0 = Clock::now();
    for (int k = 0; k < calls; ++k) call();
    if (Clock::now() - t0 > std::chrono::milliseconds(2) || calls > (1 << 24)) break;
    calls *= 2;
  }
  std::vector<double> samples;
  for (int s = 0; s < g_samples; ++s) {
    const auto t0 = Clock::now();
    for (int k = 0; k < calls; ++k) call();
    samples.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count() / calls);
  }
  std::nth_element(samples.begin(), samples.begin() + static_cast<long>(samples.size() / 2), samples.end());
  return samples[samples.size() / 2];
}

void report(const char* name, double median) {
  std::printf("{\"name\": \"%s\", \"median\": %.4g, \"unit\": \"us\"}\n", name, median);
  std::fflush(stdout);
}

hal::CameraTwist test_twist() {
  hal::CameraTwist t;
  t << 0.05F, -0.04F, 0.03F, 0.1F, -0.2F, 0.15F;
  return t;
}

void bench_resolve() {
  const ArmParameters p = viper850_parameters();
  const CameraVelocityResolver resolver(p);
  const Twist<double> xi = test_twist().cast<double>();
  report("arm_resolve_camera_twist", median_us([&] { keep(resolver.resolve(p.home, xi)); }));
}

// One 50 Hz control period of simulated time: a command and advance(0.02), the twist's sign
// flipping every period so that the arm oscillates around the ready configuration.
void bench_control_period(const char* name, bool camera) {
  const ArmParameters p = viper850_parameters();
  SimulatedArm arm(p, p.home);
  arm.enable();
  float sign = 1.0F;
  hal::JointVector joints;
  joints << 0.1F, -0.1F, 0.1F, 0.2F, -0.2F, 0.2F;
  report(name, median_us([&] {
           if (camera) {
             arm.command_camera_velocity(sign * test_twist());
           } else {
             arm.command_joint_velocity(sign * joints);
           }
           arm.advance(0.02);
           sign = -sign;
           keep(arm.joint_positions());
         }));
}

}  // namespace

int main(int argc, char** argv) {
  for (int k = 1; k < argc; ++k) {
    if (std::strcmp(argv[k], "--quick") == 0) {
      g_samples = 5;
    } else if (std::strcmp(argv[k], "--help") == 0 || std::strcmp(argv[k], "-h") == 0) {
      std::puts("usage: vs-arm-bench [--quick]\nTimes the simulated arm and prints one JSON object a line.");
      return 0;
    } else {
      std::fprintf(stderr, "vs-arm-bench: unknown argument '%s' (see --help)\n", argv[k]);
      return 2;
    }
  }
  bench_resolve();
  bench_control_period("arm_control_period_camera_twist", true);
  bench_control_period("arm_control_period_joint_velocity", false);
  return 0;
}
