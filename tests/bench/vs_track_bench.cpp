// vs-track-bench: the edge tracker's speed and accuracy on the synthetic box sequence of sim/scene
// (640×480, 150 frames, sample step 4, range 7), quoted in docs/benchmarks.md. One JSON object a
// line. Never a timed test: the machines are shared.
//   - per-frame time of track(): median and 90th percentile over the frames, median over runs,
//     split into Moving Edges (visibility, sampling, search) and pose (robust VVS);
//   - how the time grows with the number of sites (sample step 2 … 16);
//   - accuracy against the ground truth, and cv::solvePnP's given the true corner positions
//     (exact, and with 0.5 px Gaussian noise, a good corner detector);
//   - with --hybrid: edge-only against hybrid (edges + KLT face points) in the same run: on the box sequence, and
//     on the fast, blurred, richly textured box (speed 3, blur 5, no occluder, no lighting change),
//     split further into points (KLT, prediction) and refresh (rejection, re-anchoring, detection).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <random>
#include <string>
#include <vector>

#include <opencv2/calib3d.hpp>

#include "vservo/sim/scene/cao_writer.hpp"
#include "vservo/sim/scene/sequence_generator.hpp"
#include "vservo/tracker/cao_model.hpp"
#include "vservo/tracker/edge_tracker.hpp"

using namespace vservo;
using namespace vservo::tracker;

namespace {

constexpr double kPi = 3.14159265358979323846;

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(std::lround(q * static_cast<double>(v.size() - 1)))];
}

// Processor time of this thread: on the shared machine a frame's wall time also counts the time
// other jobs held the core (the 90th percentile of wall time is mostly that).
double thread_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

struct Run {
  std::vector<double> cpu_ms;
  std::vector<double> total_ms, me_ms, pose_ms, points_ms, refresh_ms, sites, points, t_err, r_err;
  int lost = 0;
};

double rotation_error(const Pose<double>& a, const Pose<double>& b) {
  return theta_u(Eigen::Matrix3d(a.linear().transpose() * b.linear())).norm();
}

Run track_sequence(const CaoModel& model, const CameraIntrinsics& camera, const std::vector<cv::Mat>& frames,
                   const std::vector<Pose<double>>& truth, int sample_step, FeatureSet features = FeatureSet::edge) {
  TrackerParameters p;
  p.sample_step = sample_step;
  p.range = 7;
  p.features = features;
  EdgeTracker tracker(model, camera, p);
  tracker.initialise(truth.front());
  Run run;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const auto start = std::chrono::steady_clock::now();
    const double cpu_start = thread_cpu_ms();
    const FrameQuality q = tracker.track(frames[k]);
    run.cpu_ms.push_back(thread_cpu_ms() - cpu_start);
    run.total_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    run.me_ms.push_back(q.moving_edges_ms);
    run.pose_ms.push_back(q.pose_ms);
    run.points_ms.push_back(q.points_ms);
    run.refresh_ms.push_back(q.refresh_ms);
    run.sites.push_back(q.sites);
    run.points.push_back(q.points);
    if (q.status != TrackingStatus::ok) ++run.lost;
    run.t_err.push_back((tracker.pose().translation() - truth[k].translation()).norm());
    run.r_err.push_back(rotation_error(tracker.pose(), truth[k]));
  }
  return run;
}

void print_timing(const char* name, int sample_step, const std::vector<Run>& runs) {
  std::vector<double> median, p90, me, pose;
  for (const Run& r : runs) {
    median.push_back(percentile(r.total_ms, 0.5));
    p90.push_back(percentile(r.total_ms, 0.9));
    me.push_back(percentile(r.me_ms, 0.5));
    pose.push_back(percentile(r.pose_ms, 0.5));
  }
  std::printf("{\"name\": \"%s\", \"sample_step\": %d, \"sites_median\": %.0f, \"median\": %.4f, \"p90\": %.4f, "
              "\"moving_edges_median\": %.4f, \"pose_median\": %.4f, \"unit\": \"ms/frame\", \"runs\": %zu}\n",
              name, sample_step, percentile(runs.front().sites, 0.5), percentile(median, 0.5), percentile(p90, 0.5),
              percentile(me, 0.5), percentile(pose, 0.5), runs.size());
}

void print_features_timing(const char* name, const std::vector<Run>& runs) {
  std::vector<double> median, p90, points, me, pose, refresh, points_p90, refresh_p90, cpu, cpu_p90;
  for (const Run& r : runs) {
    cpu.push_back(percentile(r.cpu_ms, 0.5));
    cpu_p90.push_back(percentile(r.cpu_ms, 0.9));
    points_p90.push_back(percentile(r.points_ms, 0.9));
    refresh_p90.push_back(percentile(r.refresh_ms, 0.9));
    median.push_back(percentile(r.total_ms, 0.5));
    p90.push_back(percentile(r.total_ms, 0.9));
    points.push_back(percentile(r.points_ms, 0.5));
    me.push_back(percentile(r.me_ms, 0.5));
    pose.push_back(percentile(r.pose_ms, 0.5));
    refresh.push_back(percentile(r.refresh_ms, 0.5));
  }
  std::printf("{\"name\": \"%s\", \"sites_median\": %.0f, \"points_median\": %.0f, \"median\": %.4f, \"p90\": %.4f, "
              "\"cpu_median\": %.4f, \"cpu_p90\": %.4f, "
              "\"points_ms_median\": %.4f, \"moving_edges_median\": %.4f, \"pose_median\": %.4f, "
              "\"refresh_median\": %.4f, \"points_ms_p90\": %.4f, \"refresh_p90\": %.4f, \"lost\": %d, "
              "\"unit\": \"ms/frame\", \"runs\": %zu}\n",
              name, percentile(runs.front().sites, 0.5), percentile(runs.front().points, 0.5), percentile(median, 0.5),
              percentile(p90, 0.5), percentile(cpu, 0.5), percentile(cpu_p90, 0.5), percentile(points, 0.5), percentile(me, 0.5), percentile(pose, 0.5),
              percentile(refresh, 0.5), percentile(points_p90, 0.5), percentile(refresh_p90, 0.5), runs.front().lost,
              runs.size());
}

void print_accuracy(const char* name, const std::vector<double>& t, const std::vector<double>& r) {
  std::printf("{\"name\": \"%s\", \"median\": %.4f, \"worst_mm\": %.4f, \"median_deg\": %.4f, \"worst_deg\": %.4f, "
              "\"unit\": \"mm\"}\n",
              name, 1e3 * percentile(t, 0.5), 1e3 * percentile(t, 1.0), percentile(r, 0.5) * 180 / kPi,
              percentile(r, 1.0) * 180 / kPi);
}

// cv::solvePnP (iterative, from EPnP's start) on the 8 projected box corners of every frame.
void solvepnp_accuracy(const sim::scene::ObjectModel& object, const CameraIntrinsics& camera,
                       const std::vector<Pose<double>>& truth, double noise_px, const char* name) {
  std::mt19937 rng(42);
  std::normal_distribution<double> noise(0.0, noise_px);
  std::vector<cv::Point3d> corners;
  for (std::size_t i = 0; i < 8; ++i) corners.emplace_back(object.points[i].x(), object.points[i].y(), object.points[i].z());
  std::vector<double> t_err, r_err;
  for (const Pose<double>& cMo : truth) {
    std::vector<cv::Point2d> image;
    for (std::size_t i = 0; i < 8; ++i) {
      const Eigen::Vector3d c = cMo * object.points[i];
      image.emplace_back(camera.u0 + camera.px * c.x() / c.z() + (noise_px > 0 ? noise(rng) : 0.0),
                         camera.v0 + camera.py * c.y() / c.z() + (noise_px > 0 ? noise(rng) : 0.0));
    }
    cv::Vec3d rvec, tvec;
    cv::solvePnP(corners, image, camera.camera_matrix(), cv::noArray(), rvec, tvec, false, cv::SOLVEPNP_ITERATIVE);
    Pose<double> estimate = Pose<double>::Identity();
    estimate.linear() = rotation_exp(Eigen::Vector3d(rvec[0], rvec[1], rvec[2]));
    estimate.translation() = Eigen::Vector3d(tvec[0], tvec[1], tvec[2]);
    t_err.push_back((estimate.translation() - cMo.translation()).norm());
    r_err.push_back(rotation_error(estimate, cMo));
  }
  print_accuracy(name, t_err, r_err);
}

}  // namespace

CameraIntrinsics intrinsics_of(const sim::scene::PinholeCamera& c) {
  CameraIntrinsics camera;
  camera.px = c.px;
  camera.py = c.py;
  camera.u0 = c.u0;
  camera.v0 = c.v0;
  camera.width = c.width;
  camera.height = c.height;
  return camera;
}

void render_all(const sim::scene::SequenceGenerator& generator, std::vector<cv::Mat>& frames,
                std::vector<Pose<double>>& truth) {
  for (int k = 0; k < generator.options().frames; ++k) {
    const sim::scene::SequenceFrame frame = generator.render(k);
    frames.push_back(frame.image.clone());
    truth.push_back(frame.cMo);
  }
}

// Edge-only and hybrid over the same frames, runs interleaved so that both see the same load.
void compare_features(const char* sequence, const CaoModel& model, const CameraIntrinsics& camera,
                      const std::vector<cv::Mat>& frames, const std::vector<Pose<double>>& truth, int runs) {
  std::vector<Run> edge;
  std::vector<Run> hybrid;
  for (int r = 0; r < runs; ++r) {
    edge.push_back(track_sequence(model, camera, frames, truth, 4, FeatureSet::edge));
    hybrid.push_back(track_sequence(model, camera, frames, truth, 4, FeatureSet::hybrid));
  }
  const std::string name = sequence;
  print_features_timing((name + "_edge").c_str(), edge);
  print_features_timing((name + "_hybrid").c_str(), hybrid);
  print_accuracy((name + "_edge_accuracy").c_str(), edge.front().t_err, edge.front().r_err);
  print_accuracy((name + "_hybrid_accuracy").c_str(), hybrid.front().t_err, hybrid.front().r_err);
}

int main(int argc, char** argv) {
  // One thread: OpenCV's parallel loops (KLT, blurs, corners) otherwise wait for a second core
  // that the shared machine's other jobs hold, and the 90th percentile measures them.
  cv::setNumThreads(1);
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  sim::scene::SequenceOptions options;
  options.object = sim::scene::SceneObject::box;
  options.frames = quick ? 20 : 150;
  const sim::scene::SequenceGenerator generator(options);
  const CaoLoadResult loaded = load_cao(sim::scene::to_cao(generator.model()));
  if (!loaded.model) {
    std::fprintf(stderr, "vs-track-bench: the scene's model does not load: %s\n", describe(loaded.error).c_str());
    return 1;
  }
  const CameraIntrinsics camera = intrinsics_of(generator.camera());
  std::vector<cv::Mat> frames;
  std::vector<Pose<double>> truth;
  render_all(generator, frames, truth);
  const int runs = quick ? 1 : 7;
  if (argc > 1 && std::strcmp(argv[1], "--hybrid") == 0) {
    sim::scene::SequenceOptions fast = options;
    fast.frames = 90;
    fast.speed = 3.0;
    fast.blur_samples = 5;
    fast.rich_texture = true;
    fast.occlusion = false;
    fast.lighting = false;
    const sim::scene::SequenceGenerator fast_generator(fast);
    std::vector<cv::Mat> fast_frames;
    std::vector<Pose<double>> fast_truth;
    render_all(fast_generator, fast_frames, fast_truth);
    compare_features("track_box", *loaded.model, camera, frames, truth, runs);
    compare_features("track_fast_textured_box", *loaded.model, camera, fast_frames, fast_truth, runs);
    return 0;
  }
  std::vector<Run> main_runs;
  for (int r = 0; r < runs; ++r) main_runs.push_back(track_sequence(*loaded.model, camera, frames, truth, 4));
  print_timing("track_box_step4_range7", 4, main_runs);
  print_accuracy("track_box_accuracy", main_runs.front().t_err, main_runs.front().r_err);
  for (int step : {2, 3, 6, 8, 12, 16}) {
    std::vector<Run> scaling;
    for (int r = 0; r < (quick ? 1 : 3); ++r) scaling.push_back(track_sequence(*loaded.model, camera, frames, truth, step));
    print_timing("track_box_sites_scaling", step, scaling);
  }
  solvepnp_accuracy(generator.model(), camera, truth, 0.0, "solvepnp_true_corners");
  solvepnp_accuracy(generator.model(), camera, truth, 0.5, "solvepnp_corners_noise_0.5px");
  return 0;
}
