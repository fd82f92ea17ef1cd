// Where a pixel is sampled when it is supersampled: a rank-1 (Fibonacci) lattice of N points in
// the pixel square, x_k = (k + ½)/N − ½, y_k = ((g k mod N) + ½)/N − ½. All N abscissae and all N
// ordinates are distinct (an "N-rooks" pattern), so the area covered by a near-vertical or
// near-horizontal edge is quantised in steps of 1/N pixel instead of the 1/√N of a square grid, and
// the Fibonacci generator keeps other directions nearly as good (Niederreiter 1992, ch. 5).
// A fixed lattice has one weakness: an edge parallel to one of its rows (slope g/N ≈ 0.618 for
// the Fibonacci lattice) is misplaced by the same amount in every pixel along it, up to 0.05 px.
// So each pixel shifts the lattice by its own pseudo-random vector, modulo the pixel (a
// Cranley–Patterson rotation, Cranley & Patterson 1976): still N-rooks, and the coverage error
// becomes zero-mean along any edge instead of coherent.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace vservo::sim::scene {

struct PixelSamplePattern {
  std::vector<Eigen::Vector2d> offsets;  // from the pixel centre, in pixels, each in (−½, ½)
};

// The pattern's offsets for pixel (u, v): shifted by a hash of (u, v), wrapped into the pixel.
void rotated_offsets(const PixelSamplePattern& pattern, int u, int v, std::vector<Eigen::Vector2d>& out);

// N and g consecutive Fibonacci numbers (e.g. 34, 21).
PixelSamplePattern fibonacci_lattice(int n, int g);
// The default: 34 samples per edge pixel.
PixelSamplePattern default_sample_pattern();

}  // namespace vservo::sim::scene
