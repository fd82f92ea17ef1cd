// Textures, lighting and the background: the appearance parts of the sequences.
#include <catch2/catch.hpp>

#include <cmath>

#include "vservo/sim/scene/clutter_background.hpp"
#include "vservo/sim/scene/lighting.hpp"
#include "vservo/sim/scene/texture.hpp"

using namespace vservo::sim::scene;

TEST_CASE("texture_repeats_with_its_period_so_a_cylinder_side_has_no_seam") {
  for (TexturePattern pattern : {TexturePattern::smooth_noise, TexturePattern::tinted_checker}) {
    TextureSpec spec;
    spec.pattern = pattern;
    spec.period_s = 2.0 * M_PI * 0.02;  // a 2 cm cylinder's circumference
    spec.period_t = 0.08;
    const Texture t = make_texture(spec, 42);
    for (double s : {-0.031, 0.0, 0.0123, 0.1}) {
      for (double u : {0.0, 0.017, 0.05}) {
        CHECK(t.sample(s + spec.period_s, u) == Approx(t.sample(s, u)).margin(1e-3));
        CHECK(t.sample(s, u + spec.period_t) == Approx(t.sample(s, u)).margin(1e-3));
      }
    }
  }
}

TEST_CASE("texture_stays_within_base_plus_minus_amplitude") {
  TextureSpec spec;
  spec.base = 120.0;
  spec.amplitude = 20.0;
  const Texture t = make_texture(spec, 7);
  double lo = 1e9, hi = -1e9;
  cv::minMaxLoc(t.texels(), &lo, &hi);
  CHECK(lo >= 100.0);
  CHECK(hi <= 140.0);
  CHECK(hi - lo > 10.0);  // it is a texture, not a flat grey
}

TEST_CASE("texture_same_seed_same_texels") {
  const TextureSpec spec;
  CHECK(cv::countNonZero(make_texture(spec, 3).texels() != make_texture(spec, 3).texels()) == 0);
  CHECK(cv::countNonZero(make_texture(spec, 3).texels() != make_texture(spec, 4).texels()) > 0);
}

TEST_CASE("apply_lighting_follows_gain_ramp_and_offset") {
  cv::Mat1f image(48, 64, 100.0f);
  Lighting l;
  l.gain = 0.8;
  l.offset = 10.0;
  l.gradient = 0.4;
  l.direction = 0.0;  // brighter to the right
  apply_lighting(image, l);
  // r = (u − 31.5) / 32 along the rows: I' = 0.8 (1 + 0.4 r) 100 + 10.
  for (int u : {0, 31, 63}) {
    const double r = (u - 31.5) / 32.0;
    CHECK(image(20, u) == Approx(0.8 * (1.0 + 0.4 * r) * 100.0 + 10.0));
  }
  CHECK(image(0, 10) == Approx(image(47, 10)));  // no vertical ramp at direction 0
}

TEST_CASE("lighting_change_is_neutral_at_both_ends_of_its_phase") {
  CHECK(lighting_change(0.0).is_neutral());
  const Lighting end = lighting_change(1.0);
  CHECK(end.gain == Approx(1.0));
  CHECK(end.offset == Approx(0.0).margin(1e-12));
  CHECK(end.gradient == Approx(0.0).margin(1e-12));
  CHECK(lighting_change(0.5).gain == Approx(0.65));
}

TEST_CASE("clutter_background_drifts_rigidly_and_has_strong_edges") {
  const ClutterBackground wall(cv::Size(160, 120), 5);
  const cv::Mat1f a = wall.view(0.0, 0.0), b = wall.view(3.0, -2.0);
  // Moving the wall by (3, −2) px moves its image by the same amount.
  CHECK(cv::norm(a(cv::Rect(10, 10, 100, 80)), b(cv::Rect(13, 8, 100, 80)), cv::NORM_INF) < 1e-3);
  double lo = 0.0, hi = 0.0;
  cv::minMaxLoc(a, &lo, &hi);
  CHECK(lo >= 0.0);
  CHECK(hi <= 255.0);
  // Clutter: many pixels with a grey-level step of more than 40 between neighbours.
  int strong = 0;
  for (int v = 0; v < a.rows; ++v) {
    for (int u = 0; u + 1 < a.cols; ++u) strong += std::abs(a(v, u + 1) - a(v, u)) > 40.0f ? 1 : 0;
  }
  CHECK(strong > a.rows * a.cols / 100);
}
