#include "vservo/sim/scene/sequence_generator.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

#include "vservo/sim/scene/trajectory.hpp"

namespace vservo::sim::scene {

namespace {

constexpr double kOcclusionCoverage = 0.30;
constexpr double kOccluderSpeed = 10.0;  // px per frame (300 px/s at 30 Hz), while it enters or leaves
constexpr double kOffImage = 1e9;       // leading-edge column of an occluder that is away
constexpr int kBackgroundMargin = 64;

double smoothstep(double x) { return x * x * (3.0 - 2.0 * x); }

SequenceOptions checked(const SequenceOptions& o) {
  if (o.frames < 1) throw std::invalid_argument("SequenceGenerator: frames must be >= 1");
  if (o.width < 64 || o.height < 48) throw std::invalid_argument("SequenceGenerator: image at least 64x48");
  if (!(o.noise_sigma >= 0.0)) throw std::invalid_argument("SequenceGenerator: noise sigma must be >= 0");
  if (!(o.speed > 0.0 && o.speed <= 100.0)) throw std::invalid_argument("SequenceGenerator: speed must be in (0, 100]");
  if (o.blur_samples < 1 || o.blur_samples > 64) {
    throw std::invalid_argument("SequenceGenerator: blur samples must be in [1, 64]");
  }
  return o;
}

// Distinct, reproducible seeds for the parts of the scene.
std::uint64_t sub_seed(std::uint64_t seed, std::uint64_t part) {
  return seed * 0x9E3779B97F4A7C15ULL + part * 0xBF58476D1CE4E5B9ULL;
}
// Each object gets its own textures and clutter for the same seed.
std::uint64_t object_seed(const SequenceOptions& o) {
  return sub_seed(o.seed, 1000 + static_cast<std::uint64_t>(o.object));
}

}  // namespace

SequencePhases sequence_phases(int frames) {
  SequencePhases p;
  const auto at = [frames](double fraction) { return static_cast<int>(std::lround(fraction * frames)); };
  p.occlusion_first = at(0.25);
  p.occlusion_last = at(0.55);
  p.lighting_first = at(0.60);
  p.lighting_last = at(0.90);
  return p;
}

double SequencePhases::occlusion_target(int k) const {
  if (k < occlusion_first || k >= occlusion_last) return 0.0;
  const double p = (k - occlusion_first + 0.5) / (occlusion_last - occlusion_first);
  if (p < 0.3) return kOcclusionCoverage * smoothstep(p / 0.3);
  if (p > 0.7) return kOcclusionCoverage * smoothstep((1.0 - p) / 0.3);
  return kOcclusionCoverage;
}

bool SequencePhases::in_occlusion_hold(int k) const {
  if (k < occlusion_first || k >= occlusion_last) return false;
  const double p = (k - occlusion_first + 0.5) / (occlusion_last - occlusion_first);
  return p >= 0.3 && p <= 0.7;
}

SequenceGenerator::SequenceGenerator(const SequenceOptions& options)
    : options_(checked(options)),
      model_(object_model(options.object)),
      appearance_(options.rich_texture ? rich_texture_appearance(model_, sub_seed(object_seed(options), 1))
                                       : random_appearance(model_, sub_seed(object_seed(options), 1))),
      renderer_(camera_for_size(options.width, options.height)),
      background_(cv::Size(options.width, options.height), sub_seed(object_seed(options), 2), kBackgroundMargin),
      occluder_texture_(occluder_texture(sub_seed(object_seed(options), 3))),
      phases_(sequence_phases(options.frames)) {
  plan_occluder();
}

Pose<double> SequenceGenerator::pose(int k) const {
  return object_trajectory(options_.object, options_.speed * k / kFrameRate);
}

Lighting SequenceGenerator::lighting(int k) const {
  if (!options_.lighting || k < phases_.lighting_first || k >= phases_.lighting_last) return Lighting{};
  return lighting_change((k - phases_.lighting_first + 0.5) / (phases_.lighting_last - phases_.lighting_first));
}

double SequenceGenerator::leading_edge_for_coverage(const std::vector<cv::Point>& silhouette, double coverage) const {
  // The board covers pixel (u, v) when v ≥ top_v and leading_u ≤ u − (v − v0) tan τ ≤ leading_u +
  // width, so sorting these keys gives the exact leading edge for any fraction of the silhouette's
  // pixels — as long as the board is wider than the silhouette (checked by the sequence tests).
  const Occluder shape = occluders_.front();
  const double slope = std::tan(shape.tilt);
  std::vector<double> keys;
  for (const auto& p : silhouette) {
    if (p.y >= shape.top_v) keys.push_back(p.x - (p.y - camera().v0) * slope);
  }
  if (silhouette.empty() || keys.empty()) return kOffImage;
  std::sort(keys.begin(), keys.end(), std::greater<double>());
  const std::size_t wanted =
      std::min(keys.size(), static_cast<std::size_t>(std::lround(coverage * static_cast<double>(silhouette.size()))));
  if (wanted == 0) return keys.front() + 0.5;
  const double last_in = keys[wanted - 1];
  const double first_out = wanted < keys.size() ? keys[wanted] : last_in - 1.0;
  return 0.5 * (last_in + first_out);
}

void SequenceGenerator::plan_occluder() {
  const int n = options_.frames;
  Occluder shape;
  shape.top_v = 0.08 * options_.height;
  shape.width = 0.45 * options_.width;
  shape.texture = &occluder_texture_;
  occluders_.assign(static_cast<std::size_t>(n), shape);
  occluder_shown_.assign(static_cast<std::size_t>(n), false);
  if (!options_.occlusion) return;
  std::vector<double> wanted(static_cast<std::size_t>(n), kOffImage);
  for (int k = 0; k < n; ++k) {
    const double target = phases_.occlusion_target(k);
    if (target > 0.0)
      wanted[static_cast<std::size_t>(k)] = leading_edge_for_coverage(renderer_.silhouette(model_, pose(k)), target);
  }
  // The edge enters and leaves at kOccluderSpeed at most: u(k) = min_s (wanted(s) + speed |k − s|),
  // never left of where the coverage target puts it, so the coverage is at least the target.
  const double visible_until = options_.width + std::tan(shape.tilt) * (camera().v0 - shape.top_v) + 2.0;  // top corner
  for (int k = 0; k < n; ++k) {
    double u = kOffImage;
    for (int s = 0; s < n; ++s) u = std::min(u, wanted[static_cast<std::size_t>(s)] + kOccluderSpeed * std::abs(k - s));
    occluders_[static_cast<std::size_t>(k)].leading_u = u;
    occluder_shown_[static_cast<std::size_t>(k)] = u < visible_until;
  }
}

const Occluder* SequenceGenerator::occluder(int k) const {
  if (k < 0 || k >= options_.frames) throw std::out_of_range("SequenceGenerator::occluder: frame out of range");
  return occluder_shown_[static_cast<std::size_t>(k)] ? &occluders_[static_cast<std::size_t>(k)] : nullptr;
}

// The scene at trajectory time t (seconds): the wall drifts by at most 30 · 2π · 0.05 / 30 ≈
// 0.31 px per frame at speed 1.
RenderResult SequenceGenerator::render_at(double t, const Occluder* occluder) const {
  const cv::Mat1f background =
      background_.view(30.0 * std::sin(2.0 * M_PI * 0.05 * t), 15.0 * std::sin(2.0 * M_PI * 0.07 * t + 1.0));
  SceneView view;
  view.model = &model_;
  view.appearance = &appearance_;
  view.cMo = object_trajectory(options_.object, t);
  view.occluder = occluder;
  view.background = &background;
  return renderer_.render(view);
}

// Frame k's exposure: the mean of blur_samples renderings at times spread evenly over half a frame
// interval around the frame's time; its statistics are those of the middle rendering.
RenderResult SequenceGenerator::exposure(int k) const {
  const int n = options_.blur_samples;
  const double t = options_.speed * k / kFrameRate;
  if (n == 1) return render_at(t, occluder(k));
  const double open = 0.5 * options_.speed / kFrameRate;
  RenderResult middle;
  cv::Mat1f sum;
  for (int j = 0; j < n; ++j) {
    RenderResult r = render_at(t + open * ((j + 0.5) / n - 0.5), occluder(k));
    sum = j == 0 ? r.image.clone() : cv::Mat1f(sum + r.image);
    if (2 * j + 1 == n || (n % 2 == 0 && 2 * j == n)) middle = std::move(r);
  }
  middle.image = sum / static_cast<double>(n);
  return middle;
}

SequenceFrame SequenceGenerator::render(int k) const {
  if (k < 0 || k >= options_.frames) throw std::out_of_range("SequenceGenerator::render: frame out of range");
  SequenceFrame frame;
  frame.cMo = pose(k);
  frame.render = exposure(k);
  frame.occluded_fraction = frame.render.occluded_fraction();
  cv::Mat1f lit = frame.render.image.clone();
  apply_lighting(lit, lighting(k));
  if (options_.noise_sigma > 0.0) {
    cv::RNG rng(sub_seed(object_seed(options_), 100 + static_cast<std::uint64_t>(k)));
    cv::Mat1f noise(lit.size());
    rng.fill(noise, cv::RNG::NORMAL, 0.0, options_.noise_sigma);
    lit += noise;
  }
  lit.convertTo(frame.image, CV_8U);  // rounds to nearest and saturates to [0, 255]
  return frame;
}

}  // namespace vservo::sim::scene
