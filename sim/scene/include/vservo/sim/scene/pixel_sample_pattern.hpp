// Where a pixel is sampled when it is supersampled: a rank-1 (Fibonacci) lattice of N points in
// the pixel square, x_k = (k + ½)/N − ½, y_k = ((g k mod N) + ½)/N − ½. All N abscissae and all N
// ordinates are distinct (an "N-rooks" pattern), so the area covered by a near-vertical or
// near-horizontal edge is quantised in steps of 1/N pixel instead of the 1/√N of a square grid, and
// the Fibonacci generator keeps other directions nearly as good (Niederreiter 1992, ch. 5).
#pragma once

#include <vector>

#include <Eigen/Core>

namespace vservo::sim::scene {

struct PixelSamplePattern {
  std::vector<Eigen::Vector2d> offsets;  // from the pixel centre, in pixels, each in (−½, ½)
};

// N and g consecutive Fibonacci numbers (e.g. 34, 21).
PixelSamplePattern fibonacci_lattice(int n, int g);
// The default: 34 samples per edge pixel.
PixelSamplePattern default_sample_pattern();

}  // namespace vservo::sim::scene
