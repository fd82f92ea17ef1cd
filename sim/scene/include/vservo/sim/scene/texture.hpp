// A surface texture: grey levels on a periodic grid of texels laid over the surface's own 2D
// coordinates (s, t) in metres, read by bilinear interpolation. Periodic so that the side of a
// cylinder, whose s is the arc length, closes without a seam.
#pragma once

#include <cstdint>

#include <opencv2/core.hpp>

namespace vservo::sim::scene {

class Texture {
 public:
  Texture() = default;
  // `texels` covers period_s × period_t metres (CV_32FC1, grey levels).
  Texture(cv::Mat1f texels, double period_s, double period_t);

  float sample(double s, double t) const;
  const cv::Mat1f& texels() const { return texels_; }

 private:
  cv::Mat1f texels_;
  double texels_per_s_ = 1.0;
  double texels_per_t_ = 1.0;
};

enum class TexturePattern { smooth_noise, tinted_checker };

struct TextureSpec {
  TexturePattern pattern = TexturePattern::smooth_noise;
  double period_s = 0.1;   // metres
  double period_t = 0.1;   // metres
  double cell = 0.02;      // noise lattice spacing or checker square size, metres
  double base = 128.0;     // mean grey level
  double amplitude = 20.0; // noise or tint amplitude, grey levels
  double texel = 0.0005;   // metres (0.3 px at 0.5 m for f = 600 px: finer than a pixel)
};

// Smooth value noise (two octaves, quintic interpolation on a periodic random lattice) or a
// checker of squares with random tints around the base, both seeded.
Texture make_texture(const TextureSpec& spec, std::uint64_t seed);

}  // namespace vservo::sim::scene
