#include "vservo/sim/scene/model_appearance.hpp"

#include <cmath>
#include <random>

namespace vservo::sim::scene {

namespace {

// A face's texture: base grey level 90–220 so neighbouring faces differ, moderate amplitude so the
// texture has weaker edges than the model's, half smooth noise, half tinted checker.
Texture random_texture(std::mt19937_64& rng, double period_s, double period_t) {
  std::uniform_real_distribution<double> base(90.0, 220.0);
  std::uniform_real_distribution<double> amplitude(10.0, 25.0);
  std::uniform_real_distribution<double> cell(0.008, 0.025);
  TextureSpec spec;
  spec.pattern = std::bernoulli_distribution(0.5)(rng) ? TexturePattern::smooth_noise : TexturePattern::tinted_checker;
  spec.period_s = period_s;
  spec.period_t = period_t;
  spec.base = base(rng);
  spec.amplitude = amplitude(rng);
  spec.cell = cell(rng);
  return make_texture(spec, rng());
}

// The cylinder side: arc length period exactly the circumference, so the texture closes.
Texture side_texture(std::mt19937_64& rng, double circumference) { return random_texture(rng, circumference, 0.08); }

Texture rich_texture(std::mt19937_64& rng, double base, double period_s, double period_t) {
  std::uniform_real_distribution<double> offset(-4.0, 4.0);
  std::uniform_real_distribution<double> amplitude(45.0, 60.0);
  std::uniform_real_distribution<double> cell(0.005, 0.008);
  TextureSpec spec;
  spec.pattern = TexturePattern::smooth_noise;
  spec.period_s = period_s;
  spec.period_t = period_t;
  spec.base = base + offset(rng);
  spec.amplitude = amplitude(rng);
  spec.cell = cell(rng);
  return make_texture(spec, rng());
}

}  // namespace

ModelAppearance rich_texture_appearance(const ObjectModel& model, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const double base = std::uniform_real_distribution<double>(110.0, 150.0)(rng);
  ModelAppearance a;
  for (std::size_t f = 0; f < model.faces.size(); ++f) a.faces.push_back(rich_texture(rng, base, 0.12, 0.12));
  for (const auto& c : model.cylinders) {
    const double circumference = 2.0 * M_PI * c.radius;
    a.cylinders.push_back(CylinderAppearance{rich_texture(rng, base, circumference, 0.08),
                                             rich_texture(rng, base, 0.06, 0.06), rich_texture(rng, base, 0.06, 0.06)});
  }
  return a;
}

ModelAppearance random_appearance(const ObjectModel& model, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  ModelAppearance a;
  for (std::size_t f = 0; f < model.faces.size(); ++f) a.faces.push_back(random_texture(rng, 0.12, 0.12));
  for (const auto& c : model.cylinders) {
    const double circumference = 2.0 * M_PI * c.radius;
    a.cylinders.push_back(CylinderAppearance{side_texture(rng, circumference), random_texture(rng, 0.06, 0.06),
                                             random_texture(rng, 0.06, 0.06)});
  }
  return a;
}

ModelAppearance uniform_appearance(const ObjectModel& model, float grey) {
  const Texture flat(cv::Mat1f(2, 2, grey), 1.0, 1.0);
  ModelAppearance a;
  a.faces.assign(model.faces.size(), flat);
  a.cylinders.assign(model.cylinders.size(), CylinderAppearance{flat, flat, flat});
  return a;
}

}  // namespace vservo::sim::scene
