// vs-bench: every benchmark of docs/benchmarks.md, one JSON object a line:
//   {"name": …, "median": …, "unit": "us", "baseline": …, "ratio": …}
// median over repeated samples of the per-call time (each sample long enough to dwarf the clock's
// resolution); `baseline` is a reference measured in the same run (cv::moments, a textbook
// implementation), `ratio` = baseline / median (how many times faster). --quick: fewer samples.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "vservo/app/controller.hpp"
#include "vservo/common/point_moments.hpp"
#include "vservo/hal/loopback_bus.hpp"
#include "vservo/hal/seeded_random_source.hpp"
#include "vservo/host/controller_link.hpp"
#include "vservo/hal/simulated_clock.hpp"
#include "vservo/protocol/moment_codec.hpp"
#include "vservo/common/polygon_moments.hpp"
#include "vservo/core/control_law.hpp"
#include "vservo/core/feature_error.hpp"
#include "vservo/core/invariant_selection.hpp"
#include "vservo/core/moment_servo.hpp"
#include "vservo/core/plane_pose_from_moments.hpp"
#include "vservo/host/dense_moments.hpp"
#include "vservo/host/fast_point_moments.hpp"
#include "vservo/host/graded_moments.hpp"
#include "vservo/points/corner_detection.hpp"
#include "vservo/points/frame_tracking.hpp"
#include "vservo/points/point_set_tracker.hpp"
#include "vservo/sim/planar/planar_renderer.hpp"
#include "vservo/sim/planar/planar_texture.hpp"
#include "vservo/sim/planar_shapes.hpp"
#include "vservo/sim/polygon_rasterizer.hpp"

namespace {

using namespace vservo;
using Clock = std::chrono::steady_clock;

int g_samples = 41;

template <typename T>
void keep(const T& value) {
  asm volatile("" : : "g"(&value) : "memory");  // the result is used: the work is not optimised away
}

// Median per-call time in microseconds.
double median_us(const std::function<void()>& call) {
  int calls = 1;
  for (;;) {  // calibrate: one sample lasts at least 2 ms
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

void report(const std::string& name, double median, std::optional<double> baseline = std::nullopt,
            const std::string& baseline_name = "") {
  std::printf("{\"name\": \"%s\", \"median\": %.4g, \"unit\": \"us\"", name.c_str(), median);
  if (baseline) {
    std::printf(", \"baseline\": %.4g, \"baseline_name\": \"%s\", \"ratio\": %.3g", *baseline, baseline_name.c_str(),
                *baseline / median);
  }
  std::printf("}\n");
  std::fflush(stdout);
}

CameraIntrinsics camera_of(int width, int height) {
  CameraIntrinsics c;
  c.width = width;
  c.height = height;
  c.px = c.py = 600.0 * width / 640.0;
  c.u0 = (width - 1) / 2.0;
  c.v0 = (height - 1) / 2.0;
  return c;
}

// A star polygon with `spikes` spikes filling about a third of the image: its boundary length
// grows with `spikes` at nearly constant area.
cv::Mat star_image(int width, int height, int spikes) {
  std::vector<cv::Point2d> poly;
  const double r = 0.33 * height;
  for (int k = 0; k < 2 * spikes; ++k) {
    const double a = M_PI * k / spikes;
    const double rho = (k % 2 == 0) ? r : 0.7 * r;
    poly.emplace_back(width / 2.0 + rho * std::cos(a), height / 2.0 + rho * std::sin(a));
  }
  cv::Mat img(height, width, CV_8UC1, cv::Scalar(0));
  sim::rasterize_polygon(img, poly, 255);
  return img;
}

// The textbook order-6 dense moments: per foreground pixel, every power product.
MomentSet<double> textbook_moments(const cv::Mat& img, const CameraIntrinsics& c) {
  MomentSet<double> m;
  for (int v = 0; v < img.rows; ++v) {
    const unsigned char* row = img.ptr<unsigned char>(v);
    const double y = c.normalised_y(v);
    for (int u = 0; u < img.cols; ++u) {
      if (row[u] <= 127) continue;
      const double x = c.normalised_x(u);
      double xp[7] = {1, x, x * x, 0, 0, 0, 0}, yp[7] = {1, y, y * y, 0, 0, 0, 0};
      for (int k = 3; k < 7; ++k) {
        xp[k] = xp[k - 1] * x;
        yp[k] = yp[k - 1] * y;
      }
      for_each_moment(6, [&](int i, int j, int index) { m.m[static_cast<std::size_t>(index)] += xp[i] * yp[j]; });
    }
  }
  return m;
}

void bench_dense_moments() {
  const Binarization b{127, ObjectPolarity::bright};
  struct Size {
    int w, h;
  };
  for (const Size s : {Size{320, 240}, Size{640, 480}, Size{1280, 960}, Size{1920, 1080}}) {
    const CameraIntrinsics c = camera_of(s.w, s.h);
    const DenseMomentEngine engine(c);
    const cv::Mat img = star_image(s.w, s.h, 12);
    const std::string size = std::to_string(s.w) + "x" + std::to_string(s.h);
    const double ours = median_us([&] { keep(engine.compute(img, b)); });
    const double cv_time = median_us([&] { keep(cv::moments(img, true)); });
    report("dense_moments_order6_" + size, ours, cv_time, "cv::moments(binary, order<=3)");
    if (s.w == 640) {
      report("dense_moments_order6_textbook_" + size, median_us([&] { keep(textbook_moments(img, c)); }), std::nullopt);
      for (MaskScan scan : {MaskScan::scalar, MaskScan::sse2, MaskScan::avx2}) {
        if (!DenseMomentEngine::available(scan)) continue;
        const char* names[] = {"scalar", "sse2", "avx2"};
        report(std::string("dense_moments_order6_640x480_scan_") + names[static_cast<int>(scan)],
               median_us([&] { keep(engine.compute(img, b, scan)); }));
      }
    }
  }
  const CameraIntrinsics c = camera_of(640, 480);
  const DenseMomentEngine engine(c);
  for (int spikes : {5, 20, 50, 100, 200}) {
    const cv::Mat img = star_image(640, 480, spikes);
    report("dense_moments_order6_640x480_star" + std::to_string(spikes), median_us([&] { keep(engine.compute(img, b)); }),
           median_us([&] { keep(cv::moments(img, true)); }), "cv::moments(binary, order<=3)");
  }
}

// A typical camera frame: a tilted quadrilateral of about 300 × 200 px with exact area coverage
// (supersampled 8 × 8), background 30, object 210, Gaussian noise σ = 2.
cv::Mat noisy_antialiased_frame() {
  constexpr int kSub = 8;
  const std::vector<cv::Point2d> corners = {{171.3, 142.8}, {473.9, 160.2}, {461.4, 350.6}, {168.7, 331.1}};
  std::vector<cv::Point2d> fine;
  for (const cv::Point2d& p : corners) fine.emplace_back((p.x + 0.5) * kSub - 0.5, (p.y + 0.5) * kSub - 0.5);
  cv::Mat big(480 * kSub, 640 * kSub, CV_8UC1, cv::Scalar(0));
  sim::rasterize_polygon(big, fine, 255);
  cv::Mat coverage;
  cv::resize(big, coverage, cv::Size(640, 480), 0, 0, cv::INTER_AREA);
  cv::Mat levels;
  coverage.convertTo(levels, CV_32F, 180.0 / 255.0, 30.0);
  cv::Mat noise(480, 640, CV_32F);
  cv::RNG rng(3);
  rng.fill(noise, cv::RNG::NORMAL, 0.0, 2.0);
  cv::Mat frame;
  cv::Mat(levels + noise).convertTo(frame, CV_8U);
  return frame;
}

// The definition the one pass replaces: the mean of the binary moments over t = low … high − 1.
MomentSet<double> layer_cake_moments(const DenseMomentEngine& engine, const cv::Mat& gray,
                                     const GradedBinarization& g) {
  MomentSet<double> sum;
  for (int t = g.low; t < g.high; ++t) {
    const MomentSet<double> layer = engine.compute(gray, Binarization{t, g.polarity});
    for (std::size_t k = 0; k < sum.m.size(); ++k) sum.m[k] += layer.m[k];
  }
  for (double& m : sum.m) m /= g.high - g.low;
  return sum;
}

// Graded and binary moments of the same typical frame, against the layer cake and cv::moments.
void bench_graded_moments() {
  const DenseMomentEngine engine(camera_of(640, 480));
  const cv::Mat frame = noisy_antialiased_frame();
  const GradedBinarization g = graded_binarization(frame, ObjectPolarity::bright);
  report("graded_dense_moments_order6_640x480_noisy_frame",
         median_us([&] { keep(graded_dense_moments(engine, frame, g)); }),
         median_us([&] { keep(layer_cake_moments(engine, frame, g)); }),
         "layer cake: mean of " + std::to_string(g.high - g.low) + " binary passes");
  report("graded_levels_640x480_noisy_frame",
         median_us([&] { keep(graded_binarization(frame, ObjectPolarity::bright)); }));
  const Binarization otsu{otsu_threshold(frame), ObjectPolarity::bright};
  cv::Mat binary;
  cv::threshold(frame, binary, otsu.threshold, 255, cv::THRESH_BINARY);
  report("dense_moments_order6_640x480_noisy_frame", median_us([&] { keep(engine.compute(frame, otsu)); }),
         median_us([&] { keep(cv::moments(binary, true)); }), "cv::moments(binary, order<=3)");
}

// One 640×480 frame of the closed loop's planar scene: complex_shape at 0.5 m, tilted. The
// baseline is the binary pixel-centre rasteriser of the same projected polygon (no coverage, no
// lighting, no noise).
void bench_render() {
  Pose<double> cMo = Pose<double>::Identity();
  cMo.linear() = rotation_exp(Eigen::Vector3d(0.3, -0.2, 0.4));
  cMo.translation() = Eigen::Vector3d(0.02, -0.01, 0.5);
  sim::SimCamera camera;
  const sim::PlanarRenderer renderer(camera);
  sim::PlanarScene scene;
  scene.object = sim::polygon_object(sim::complex_shape());
  std::vector<cv::Point2d> projected;
  for (const Eigen::Vector2d& p : sim::complex_shape()) {
    const Eigen::Vector2d uv = camera.project(cMo * Eigen::Vector3d(p.x(), p.y(), 0.0));
    projected.emplace_back(uv.x(), uv.y());
  }
  const double binary = median_us([&] {
    cv::Mat img(480, 640, CV_8UC1, cv::Scalar(30));
    sim::rasterize_polygon(img, projected, 220);
    keep(img);
  });
  report("render_planar_640x480_complex_shape", median_us([&] { keep(renderer.render(scene, cMo)); }), binary,
         "rasterize_polygon (binary, pixel centres)");
  scene.noise_sigma = 2.0;
  scene.gain = 0.9;
  scene.offset = 5.0;
  report("render_planar_640x480_complex_shape_lighting_noise",
         median_us([&] { keep(renderer.render(scene, cMo, 1)); }));
  scene.noise_sigma = 0.0;
  sim::PlacedObject board{sim::rectangle_object(0.06, 0.04, 100.0), Pose<double>::Identity()};
  board.object_M_this.translation() = Eigen::Vector3d(0.03, 0.0, -0.1);
  scene.others.push_back(board);
  report("render_planar_640x480_complex_shape_occluder", median_us([&] { keep(renderer.render(scene, cMo)); }));
  scene.others.clear();
  camera.distortion = {-0.28, 0.09, 1.2e-3, -8e-4, -0.012};
  const sim::PlanarRenderer distorted(camera);
  report("render_planar_640x480_complex_shape_distortion", median_us([&] { keep(distorted.render(scene, cMo)); }));
  cv::Mat1b texels(150, 210, static_cast<unsigned char>(0));
  cv::ellipse(texels, cv::Point(105, 75), cv::Size(90, 60), 20.0, 0.0, 360.0, cv::Scalar(255), cv::FILLED);
  scene.object = sim::bitmap_object(texels, 0.001);
  report("render_planar_640x480_bitmap_210x150", median_us([&] { keep(renderer.render(scene, cMo)); }));
}

void bench_point_moments() {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-0.4, 0.4);
  std::vector<double> x(1000), y(1000);
  for (std::size_t k = 0; k < 1000; ++k) {
    x[k] = u(rng);
    y[k] = u(rng);
  }
  std::vector<float> xf(x.begin(), x.end()), yf(y.begin(), y.end());
  // The host's build (multiversioned, AVX2 + FMA where the CPU has it) against the portable one.
  const double portable = median_us([&] { keep(point_moments(x.data(), y.data(), 1000)); });
  report("discrete_moments_order6_1000_points_double", median_us([&] { keep(fast_point_moments(x.data(), y.data(), 1000)); }),
         portable, "portable build (baseline x86-64)");
  const double portable_float = median_us([&] { keep(point_moments(xf.data(), yf.data(), 1000)); });
  report("discrete_moments_order6_1000_points_float", median_us([&] { keep(fast_point_moments(xf.data(), yf.data(), 1000)); }),
         portable_float, "portable build (baseline x86-64)");
}

// Point tracking (docs/tracker.md, "Point tracking"): 30 corners of the textured plate at 640×480,
// from one image to the next (the camera 1.5 mm and 0.3° apart, about 2 px of motion): SSD at
// integer pixels (15×15 windows, ±12 px) and pyramidal Lucas–Kanade (21×21, 3 levels, forward and
// backward); then one image of the point-set tracker with each (predicted view, RANSAC), the two
// images alternated.
void bench_point_tracking() {
  const sim::SimCamera camera;
  const sim::PlanarRenderer renderer(camera);
  sim::PlanarScene scene;
  scene.object = sim::textured_rectangle_object(sim::random_blob_texture(160, 120, 0.3 / 160, 7));
  scene.noise_sigma = 1.0;
  Pose<double> first = Pose<double>::Identity();
  first.translation() = Eigen::Vector3d(0.0, 0.0, 0.5);
  Pose<double> second = first;
  second.linear() = rotation_exp(Eigen::Vector3d(0.0, 0.0, 0.005));
  second.translation() += Eigen::Vector3d(0.0015, -0.0005, 0.0);
  const cv::Mat1b a = renderer.render(scene, first, 1);
  const cv::Mat1b b = renderer.render(scene, second, 2);
  points::CornerDetectionParameters corners;
  corners.max_corners = 30;
  corners.min_distance_px = 25.0;
  const std::vector<cv::Point2f> start = points::detect_corners(a, corners).corners;
  report("harris_corners_30_subpixel_640x480", median_us([&] { keep(points::detect_corners(a, corners)); }));
  report("ssd_track_30_points_640x480",
         median_us([&] { keep(points::track_ssd(a, b, start, points::SsdParameters{})); }));
  report("klt_track_30_points_640x480_forward_backward",
         median_us([&] { keep(points::track_klt(a, b, start, points::KltParameters{})); }));
  for (const points::TrackingMethod method : {points::TrackingMethod::ssd, points::TrackingMethod::klt}) {
    points::PointSetTrackerCreation created =
        points::PointSetTracker::create(a, start, points::point_set_defaults(method));
    points::PointSetTracker& tracker = *created.tracker;
    bool odd = false;
    keep(tracker.track(b));  // the first image is matched (ORB); the timed ones are tracked
    report(method == points::TrackingMethod::ssd ? "point_set_tracker_ssd_30_points_640x480"
                                                 : "point_set_tracker_klt_30_points_640x480",
           median_us([&] {
             odd = !odd;
             keep(tracker.track(odd ? a : b));
           }));
  }
}

// Features, current-pose L and the control law from a moment set: the controller's per-image math.
template <typename S>
void bench_control_step(const char* scalar) {
  std::vector<S> xs, ys;
  for (const auto& p : sim::complex_shape()) {
    xs.push_back(static_cast<S>(p.x() / 0.5));
    ys.push_back(static_cast<S>(p.y() / 0.5));
  }
  const MomentSet<S> desired = polygon_moments(xs.data(), ys.data(), xs.size());
  for (auto& v : xs) v = static_cast<S>(v * S(0.9) + S(0.02));
  const MomentSet<S> current = polygon_moments(xs.data(), ys.data(), xs.size());
  const Plane<S> plane = Plane<S>::fronto_parallel(S(0.5));
  const FeatureConfig config = select_invariants(desired, plane, S(0.5), ObjectSymmetry::non_symmetric).config;
  const auto ref = make_feature_reference(desired, S(0.5), config).reference;
  const auto desired_sample = compute_features_and_interaction(desired, plane, config, ref);
  const ControlLawConfig<S> law;
  report(std::string("features_current_L_control_law_") + scalar, median_us([&] {
           const auto sample = compute_features_and_interaction(current, plane, config, ref);
           keep(compute_velocity(feature_error(sample.s, desired_sample.s, config.alpha), sample.interaction, law));
         }));
  report(std::string("features_desired_L_control_law_") + scalar, median_us([&] {
           const auto f = compute_features(current, config, ref);
           keep(compute_velocity(feature_error(f.s, desired_sample.s, config.alpha), desired_sample.interaction, law));
         }));
  report(std::string("pseudo_inverse_6x6_") + scalar, median_us([&] { keep(pseudo_inverse(desired_sample.interaction)); }));
}

// The plane-pose law's estimate from the moments (firmware/core/plane_pose_from_moments.hpp) of the
// complex shape seen with 30° of tilt and 40° of roll: the first image's global start, and a warm
// start from the previous image's pose (two views 1 mm and 0.1° apart, alternated), then the whole
// law's step (estimate, 2½D features, control law).
template <typename S>
void bench_plane_pose(const char* scalar) {
  const auto moments_at = [](const Pose<double>& cMo) {
    std::vector<S> x, y;
    for (const auto& p : sim::complex_shape()) {
      const Eigen::Vector3d c = cMo * Eigen::Vector3d(p.x(), p.y(), 0.0);
      x.push_back(static_cast<S>(c.x() / c.z()));
      y.push_back(static_cast<S>(c.y() / c.z()));
    }
    return polygon_moments(x.data(), y.data(), x.size());
  };
  Pose<double> desired = Pose<double>::Identity();
  desired.translation() << 0.0, 0.0, 0.5;
  Pose<double> view = Pose<double>::Identity();
  view.linear() = rotation_exp<double>(Eigen::Vector3d(0.0, 0.0, 40.0 * M_PI / 180.0)) *
                  rotation_exp<double>(Eigen::Vector3d(30.0 * M_PI / 180.0, 0.0, 0.0));
  view.translation() << 0.02, -0.01, 0.55;
  Pose<double> next = view;
  next.translation().x() += 0.001;
  next.linear() = rotation_exp<double>(Eigen::Vector3d(0.0, 0.1 * M_PI / 180.0, 0.0)) * next.linear();
  const MomentSet<S> reference = moments_at(desired);
  const MomentSet<S> current[2] = {moments_at(view), moments_at(next)};
  PlanePoseFromMoments<S> estimator;
  estimator.set_desired(reference);
  report(std::string("plane_pose_global_start_") + scalar, median_us([&] {
           estimator.restart();
           keep(estimator.estimate(current[0]));
         }));
  int k = 0;
  report(std::string("plane_pose_warm_start_") + scalar, median_us([&] { keep(estimator.estimate(current[k++ & 1])); }));
  MomentServoSettings settings;
  settings.law = MomentLaw::plane_pose;
  MomentServo<S> servo;
  servo.set_desired(reference, S(0.5), settings);
  const ControlLawConfig<S> law;
  report(std::string("plane_pose_law_step_") + scalar, median_us([&] { keep(servo.step(current[k++ & 1], law)); }));
}

// An arm that accepts every command and never moves: the step's cost without the arm's.
class StillArm final : public vservo::hal::Arm {
  vservo::hal::ArmStatus do_enable() override { enabled_ = true; return vservo::hal::ArmStatus::ok; }
  void do_emergency_stop() override { enabled_ = false; }
  bool do_enabled() const override { return enabled_; }
  vservo::hal::ArmStatus do_command_camera_velocity(const vservo::hal::CameraTwist&) override { return vservo::hal::ArmStatus::ok; }
  vservo::hal::ArmStatus do_command_joint_velocity(const vservo::hal::JointVector&) override { return vservo::hal::ArmStatus::ok; }
  vservo::hal::ArmStatus do_read_joint_state(vservo::hal::JointState& out) const override {
    out = {};
    return vservo::hal::ArmStatus::ok;
  }
  bool enabled_ = false;
};

// One full controller step (docs/benchmarks.md, "The controller step"): drain and decode the 15 frames of a moment sample
// from the loopback bus, features and the current-pose L (L̂ = mean of L* and L), pseudo-inverse,
// control law, saturation, arm command, encode and send the telemetry (5 frames).
template <typename S>
void bench_controller_step(const char* scalar) {
  using namespace vservo;
  namespace proto = vservo::protocol;
  hal::SimulatedClock clock(1000000);
  hal::LoopbackBus bus(clock);
  hal::LoopbackNode controller_node(bus);
  hal::LoopbackNode host(bus);
  // The host ignores the telemetry; it takes only the session announcement.
  const hal::CanFilter announcements{proto::id_of(proto::kSessionAnnounce), proto::kMaxStandardId};
  host.set_filters(&announcements, 1);
  StillArm arm;
  hal::SeededRandomSource random(1);
  const proto::AesKey key = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16};
  app::ControllerConfig<S> config;
  config.key = key;
  app::Controller<S> controller(controller_node, arm, clock, random, config);
  const auto object = sim::complex_shape();
  const auto moments_at = [&](const Pose<double>& cMo) {
    std::vector<double> x, y;
    for (const auto& p : object) {
      const Eigen::Vector3d c = cMo * Eigen::Vector3d(p.x(), p.y(), 0.0);
      x.push_back(c.x() / c.z());
      y.push_back(c.y() / c.z());
    }
    return polygon_moments(x.data(), y.data(), x.size());
  };
  Pose<double> desired = Pose<double>::Identity();
  desired.translation() = Eigen::Vector3d(0, 0, 0.5);
  Pose<double> current = desired;
  current.linear() = rotation_exp(Eigen::Vector3d(0.1, -0.1, 0.3));
  current.translation() = Eigen::Vector3d(0.02, -0.01, 0.55);
  ControllerLink link(host, key);
  const auto sent = [](const LinkStatus& status) {
    if (!status.ok()) {
      std::fprintf(stderr, "vs-bench: cannot send to the benchmarked controller: %s\n", describe(status));
      std::exit(1);
    }
  };
  sent(link.open_session());
  controller.step();
  link.poll();
  MomentServoSelection selection;
  selection.interaction_model = 2;
  sent(link.select(selection));
  sent(link.desired_moments(moments_at(desired)));
  sent(link.command(proto::CommandCode::enable));
  controller.step();
  // The samples of the timed steps, authenticated beforehand (fresh values, one a step), so that
  // the figure is the controller's step with its MAC check, not the host's encoding.
  proto::SecureChannel channel(key);
  channel.set_session(link.session());
  std::vector<proto::EncodedSample> samples(1U << 15U);
  const proto::MessageSpec& spec = proto::message(proto::kMomentSample);
  const MomentSet<double> measured = moments_at(current);
  for (std::size_t k = 0; k < samples.size(); ++k) {
    samples[k] = proto::encode_moments(spec, measured, static_cast<std::uint8_t>(k % 16));
    proto::authenticate(spec, samples[k].frames.data(), channel, static_cast<std::uint32_t>(k));
  }
  std::size_t next = 0;
  report(std::string("controller_step_moments_current_L_") + scalar, median_us([&] {
           const proto::EncodedSample& sample = samples[std::min(next++, samples.size() - 1)];
           for (int f = 0; f < sample.frame_count; ++f) host.send(sample.frames[static_cast<std::size_t>(f)]);
           clock.advance(10000);
           controller.step();
         }));
  if (controller.state() != proto::SupervisorState::servoing) {
    std::fprintf(stderr, "vs-bench: the benchmarked controller left servoing (%s)\n", proto::to_string(controller.fault()));
    std::exit(1);
  }
  // The step's share of authentication: the AES-128-CMAC of one moment sample (116 bytes), which
  // the receiver computes to check it (the same whatever the scalar: reported once).
  if (std::string(scalar) == "double") {
    std::array<proto::Payload, proto::kMaxFramesPerMessage> payloads{};
    for (int f = 0; f < samples[0].frame_count; ++f) {
      payloads[static_cast<std::size_t>(f)] = samples[0].frames[static_cast<std::size_t>(f)].data;
    }
    std::uint32_t freshness = 0;
    report("moment_sample_mac", median_us([&] { keep(freshness ^= channel.mac(spec, payloads.data(), freshness)); }));
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::string only;
  for (int k = 1; k < argc; ++k) {
    if (std::strcmp(argv[k], "--quick") == 0) {
      g_samples = 5;
    } else if (std::strcmp(argv[k], "--only") == 0 && k + 1 < argc) {
      only = argv[++k];
      if (only != "dense" && only != "points" && only != "control" && only != "controller" && only != "render" &&
          only != "tracking") {
        std::fprintf(stderr, "vs-bench: --only takes dense, points, control, controller, render or tracking, not '%s'\n",
                     only.c_str());
        return 2;
      }
    } else if (std::strcmp(argv[k], "--help") == 0 || std::strcmp(argv[k], "-h") == 0) {
      std::puts(
          "usage: vs-bench [--quick] [--only dense|points|control|controller|render|tracking]\n"
          "Runs the benchmarks (all, or one group) and prints one JSON object a line.");
      return 0;
    } else {
      std::fprintf(stderr, "vs-bench: unknown argument '%s' (see --help)\n", argv[k]);
      return 2;
    }
  }
  const auto wanted = [&](const char* group) { return only.empty() || only == group; };
  if (wanted("dense")) {
    bench_dense_moments();
    bench_graded_moments();
  }
  if (wanted("points")) bench_point_moments();
  if (wanted("control")) {
    bench_control_step<double>("double");
    bench_control_step<float>("float");
    bench_plane_pose<double>("double");
    bench_plane_pose<float>("float");
  }
  if (wanted("controller")) {
    bench_controller_step<double>("double");
    bench_controller_step<float>("float");
  }
  if (wanted("render")) bench_render();
  if (wanted("tracking")) bench_point_tracking();
  return 0;
}
