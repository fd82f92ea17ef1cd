// A grey-level image mapped onto a planar object's plane z = 0 (metres), so that simulated images
// have corners and texture to track (paper §2.3: points extracted by a Harris detector). Texel
// (column i, row j) is the square [ox + i s, ox + (i+1) s] × [oy + j s, oy + (j+1) s],
// s = texel_size, (ox, oy) = origin; the renderer samples it bilinearly between texel centres at
// the point of the plane each pixel centre's ray meets (the inverse of the plane-to-image map).
#pragma once

#include <cstdint>
#include <string>

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace vservo::sim {

struct PlanarTexture {
  cv::Mat1b image;  // grey levels before lighting; empty: no texture
  double texel_size = 0.0;
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();

  bool empty() const { return image.empty(); }
  double width() const { return image.cols * texel_size; }   // metres along x
  double height() const { return image.rows * texel_size; }  // metres along y
  // Throws std::invalid_argument naming the field: a non-positive or non-finite texel size, a
  // non-finite origin (an empty texture is valid: it is no texture).
  void validate() const;
};

// `image` centred on the object origin, texels of `texel_size` metres.
PlanarTexture centred_texture(const cv::Mat1b& image, double texel_size);

// A checkerboard of squares_x × squares_y squares of side `square_size` metres, each
// `texels_per_square` texels wide, alternately `dark` and `light`, square (0, 0) dark, centred on
// the object origin. Its inner corners are at ((i − squares_x/2) a, (j − squares_y/2) a),
// a = square_size, 0 < i < squares_x, 0 < j < squares_y: a closed-form ground truth for detectors.
PlanarTexture checkerboard_texture(int squares_x, int squares_y, double square_size, int texels_per_square = 16,
                                   unsigned char dark = 40, unsigned char light = 220);

// Random rectangles and discs of random grey levels over a mid-grey ground, lightly blurred
// (Gaussian, σ = 0.7 texel, so edges are not aliased when magnified): corners everywhere and no
// repeated structure, the same for the same seed. width_texels × height_texels, centred.
PlanarTexture random_blob_texture(int width_texels, int height_texels, double texel_size, std::uint64_t seed = 1);

// An image file (any format OpenCV reads), converted to grey, centred. Throws std::invalid_argument
// naming the path when it cannot be read.
PlanarTexture load_texture(const std::string& path, double texel_size);

}  // namespace vservo::sim
