#include "vservo/sim/planar/planar_texture.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace vservo::sim {

void PlanarTexture::validate() const {
  if (empty()) return;
  if (!(std::isfinite(texel_size) && texel_size > 0.0)) {
    throw std::invalid_argument("PlanarTexture.texel_size must be positive and finite");
  }
  if (!origin.allFinite()) throw std::invalid_argument("PlanarTexture.origin must be finite");
}

PlanarTexture centred_texture(const cv::Mat1b& image, double texel_size) {
  if (image.empty()) throw std::invalid_argument("centred_texture: the image is empty");
  PlanarTexture texture;
  texture.image = image.clone();
  texture.texel_size = texel_size;
  texture.origin = -0.5 * texel_size * Eigen::Vector2d(image.cols, image.rows);
  texture.validate();
  return texture;
}

PlanarTexture checkerboard_texture(int squares_x, int squares_y, double square_size, int texels_per_square,
                                   unsigned char dark, unsigned char light) {
  if (squares_x < 1 || squares_y < 1) throw std::invalid_argument("checkerboard_texture: squares must be positive");
  if (texels_per_square < 1) throw std::invalid_argument("checkerboard_texture: texels_per_square must be positive");
  cv::Mat1b image(squares_y * texels_per_square, squares_x * texels_per_square);
  for (int row = 0; row < image.rows; ++row) {
    for (int col = 0; col < image.cols; ++col) {
      const bool odd = ((row / texels_per_square) + (col / texels_per_square)) % 2 == 1;
      image(row, col) = odd ? light : dark;
    }
  }
  return centred_texture(image, square_size / texels_per_square);
}

PlanarTexture random_blob_texture(int width_texels, int height_texels, double texel_size, std::uint64_t seed) {
  if (width_texels < 8 || height_texels < 8) throw std::invalid_argument("random_blob_texture: at least 8 × 8 texels");
  cv::Mat1b image(height_texels, width_texels, static_cast<unsigned char>(128));
  cv::RNG rng(seed | 1U);  // cv::RNG treats a zero state specially
  // About one shape per 150 texels², sizes from 3 to 12 % of the shorter side: dense enough that
  // any 15 × 15 window of a magnified view holds an edge, sparse enough that corners stay apart.
  const int shorter = std::min(width_texels, height_texels);
  const int count = width_texels * height_texels / 150;
  for (int k = 0; k < count; ++k) {
    const cv::Point centre(rng.uniform(0, width_texels), rng.uniform(0, height_texels));
    const int size = std::max(2, rng.uniform(shorter * 3 / 100, shorter * 12 / 100 + 1));
    const cv::Scalar grey(rng.uniform(10, 246));
    if (rng.uniform(0, 3) == 0) {
      cv::circle(image, centre, size / 2, grey, cv::FILLED, cv::LINE_AA);
    } else {
      const cv::Size half(size / 2 + 1, rng.uniform(size / 4 + 1, size + 1) / 2 + 1);
      cv::rectangle(image, centre - cv::Point(half.width, half.height), centre + cv::Point(half.width, half.height),
                    grey, cv::FILLED);
    }
  }
  cv::GaussianBlur(image, image, cv::Size(0, 0), 0.7);
  return centred_texture(image, texel_size);
}

PlanarTexture load_texture(const std::string& path, double texel_size) {
  const cv::Mat image = cv::imread(path, cv::IMREAD_GRAYSCALE);
  if (image.empty()) throw std::invalid_argument("load_texture: cannot read an image from '" + path + "'");
  return centred_texture(image, texel_size);
}

}  // namespace vservo::sim
