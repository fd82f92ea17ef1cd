// The object plane in the camera frame, written as 1/Z = A x + B y + C for the normalised image
// point (x, y) (Chaumette 2004). A plane with unit normal n and distance d (n·P = d) has
// A = n_x/d, B = n_y/d, C = n_z/d; a fronto-parallel plane at depth Z is (0, 0, 1/Z).
#pragma once

namespace vservo {

template <typename S>
struct Plane {
  S a = S(0);
  S b = S(0);
  S c = S(0);

  static constexpr Plane fronto_parallel(S depth) { return {S(0), S(0), S(1) / depth}; }
};

}  // namespace vservo
